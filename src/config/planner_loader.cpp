#include "gg/config/planner_loader.h"

#include <charconv>
#include <optional>
#include <system_error>

#include "planner_sections.h"
#include "yaml_reader.h"

#include "gg/common/error.h"
#include "gg/planners/local_stage.h"

namespace gg::config {
namespace {

// planner.window_half_x / _y when given: a finite number > 0.
std::optional<double> plannerWindowHalf(YamlMap& p, const std::string& key) {
  if (!p.has(key)) return std::nullopt;
  const double v = p.number(key);
  if (!(v > 0.0)) p.fail(key, "must be > 0 (the sliding window's half extent, m)");
  return v;
}

// Makes the planner's window and the gain's one (see loadPlannerFile()).
void joinWindows(const std::string& path, const std::optional<double> (&planner)[2],
                 bool gain_window_given, PlannerFile& out) {
  const char* const keys[2] = {kWindowHalfXParam, kWindowHalfYParam};
  const char* const axes[2] = {"x", "y"};
  for (int a = 0; a < 2; ++a) {
    if (!planner[a]) continue;
    double& gain = out.gain.window_half_extent_m[a];
    if (gain_window_given && gain != *planner[a]) {
      throw ConfigError(path + ": planner." + keys[a] + " (" + shortest(*planner[a]) +
                        ") and gain.window_half_extent_m." + axes[a] + " (" + shortest(gain) +
                        ") differ: the planner grows its graph in the window the gain counts "
                        "in; give the window once, or the same value in both");
    }
    gain = *planner[a];
  }
  out.planner_params.erase(kWindowHalfXParam);
  out.planner_params.erase(kWindowHalfYParam);
  out.planner_params = plannerParamsWithWindow(out.planner_params, out.gain);
}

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
  c.known_cell_weight = g.number("known_cell_weight", c.known_cell_weight);
  c.beyond_window_passable = g.boolean("beyond_window_passable", c.beyond_window_passable);
  c.hull_wall_radius_m = g.number("hull_wall_radius_m", c.hull_wall_radius_m);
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
  c.storey_band_m = h.number("storey_band_m", c.storey_band_m);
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

void readPlannerSections(YamlMap& top, const std::string& path, PlannerFile& out) {
  try {
    std::optional<double> planner_window[2];
    if (top.has("planner")) {
      YamlMap p = top.map("planner");
      planner_window[0] = plannerWindowHalf(p, kWindowHalfXParam);
      planner_window[1] = plannerWindowHalf(p, kWindowHalfYParam);
      out.planner_params = p.scalars();
      planners::validatePlannerParams(out.planner_params);
    }
    bool gain_window_given = false;
    if (top.has("gain")) {
      YamlMap g = top.map("gain");
      gain_window_given = g.has("window_half_extent_m");
      readGain(g, out.gain);
      g.finish();
    }
    if (top.has("hull")) {
      YamlMap h = top.map("hull");
      readHull(h, out.hull);
      h.finish();
    }
    joinWindows(path, planner_window, gain_window_given, out);
    out.gain.validate();
    out.hull.validate();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw ConfigError(path + ": " + what);
  }
}

PlannerFile loadPlannerFile(const std::string& path) {
  YamlMap top(loadYamlFile(path), path, "");
  PlannerFile out;
  readPlannerSections(top, path, out);
  top.finish();
  return out;
}

std::map<std::string, std::string> plannerParamsWithWindow(
    const std::map<std::string, std::string>& params, const gain::GainConfig& gain) {
  std::map<std::string, std::string> out = params;
  const char* const keys[2] = {kWindowHalfXParam, kWindowHalfYParam};
  const char* const axes[2] = {"x", "y"};
  for (int a = 0; a < 2; ++a) {
    const double value = gain.window_half_extent_m[a];
    const auto it = out.find(keys[a]);
    if (it != out.end()) {
      const std::string& text = it->second;
      double given = 0.0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), given);
      const std::string both = std::string("planner parameter ") + keys[a] + " ('" + text +
                               "') and gain.window_half_extent_m." + axes[a] + " (" +
                               shortest(value) + ")";
      if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
        throw ConfigError(both + ": the planner parameter is not a number");
      }
      if (given != value) {
        throw ConfigError(both + " differ: the planner and the gain share one sliding window");
      }
    }
    out[keys[a]] = shortest(value);
  }
  return out;
}

}  // namespace gg::config
