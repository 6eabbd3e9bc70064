#include "gg/config/planner_loader.h"

#include "yaml_reader.h"

#include "gg/common/error.h"

namespace gg::config {
namespace {

PointLabel parseLabel(YamlMap& m, const std::string& key, const std::string& name) {
  if (name == "successful") return PointLabel::kSuccessful;
  if (name == "occupied") return PointLabel::kOccupied;
  if (name == "unknown") return PointLabel::kUnknown;
  if (name == "beyond_window") return PointLabel::kBeyondWindow;
  m.fail(key, "'" + name + "' is not a label (successful, occupied, unknown, beyond_window)");
}

void readGain(YamlMap& g, gain::GainConfig& c) {
  c.method = gain::parseGainMethod(g.string("method", toString(c.method)));
  c.range_m = g.number("range_m", c.range_m);
  c.slab_below_m = g.number("slab_below_m", c.slab_below_m);
  c.slab_above_m = g.number("slab_above_m", c.slab_above_m);
  c.cell_size_m = g.number("cell_size_m", c.cell_size_m);
  c.crossing_rule = gain::parseCrossingRule(g.string("crossing_rule", toString(c.crossing_rule)));
  c.edge_passability =
      gain::parseEdgePassability(g.string("edge_passability", toString(c.edge_passability)));
  c.min_effective_gain = g.number("min_effective_gain", c.min_effective_gain);
  c.vertical_fov_deg = g.number("vertical_fov_deg", c.vertical_fov_deg);
  c.reproduce_dsvp_fov_bug = g.boolean("reproduce_dsvp_fov_bug", c.reproduce_dsvp_fov_bug);
  c.clip_to_window = g.boolean("clip_to_window", c.clip_to_window);
  if (g.has("window_half_extent_m")) c.window_half_extent_m = g.vec3("window_half_extent_m");
  if (g.has("ranking")) {
    YamlMap r = g.map("ranking");
    gain::RankingConfig& k = c.ranking;
    k.min_gain_range_m = r.number("min_gain_range_m", k.min_gain_range_m);
    k.direction_coeff = r.number("direction_coeff", k.direction_coeff);
    k.degressive_coeff = r.number("degressive_coeff", k.degressive_coeff);
    k.surround_range_m = r.number("surround_range_m", k.surround_range_m);
    k.density_coeff = r.number("density_coeff", k.density_coeff);
    k.dtw_log_floor = r.number("dtw_log_floor", k.dtw_log_floor);
    r.finish();
  }
}

void readHull(YamlMap& h, hull::HullConfig& c) {
  c.downsample_cell = h.number("downsample_cell", c.downsample_cell);
  c.max_edge_length = h.number("max_edge_length", c.max_edge_length);
  c.narrow_gap_length = h.number("narrow_gap_length", c.narrow_gap_length);
  c.narrow_gap_measure =
      hull::parseNarrowGapMeasure(h.string("narrow_gap_measure", toString(c.narrow_gap_measure)));
  const std::vector<std::string> names = h.strings("label_precedence", {});
  if (names.empty()) return;
  if (names.size() != 4) h.fail("label_precedence", "expected a list of the four labels");
  for (std::size_t i = 0; i < 4; ++i) {
    c.label_precedence[i] = parseLabel(h, "label_precedence", names[i]);
  }
}

}  // namespace

PlannerFile loadPlannerFile(const std::string& path) {
  YamlMap top(loadYamlFile(path), path, "");
  PlannerFile out;
  try {
    if (top.has("planner")) {
      YamlMap p = top.map("planner");
      out.planner_params = p.scalars();
    }
    if (top.has("gain")) {
      YamlMap g = top.map("gain");
      readGain(g, out.gain);
      g.finish();
    }
    if (top.has("hull")) {
      YamlMap h = top.map("hull");
      readHull(h, out.hull);
      h.finish();
    }
    top.finish();
    out.gain.validate();
    out.hull.validate();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw ConfigError(path + ": " + what);
  }
  return out;
}

}  // namespace gg::config
