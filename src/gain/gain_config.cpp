#include "gg/gain/gain_config.h"

#include <cmath>

#include "gg/common/config_checks.h"
#include "gg/common/error.h"

namespace gg::gain {
namespace {

// Largest gain range (m). Far beyond any LiDAR; it keeps every lattice product within 64 bits.
constexpr double kMaxRange = 1000.0;

bool isEvenMillimetres(double metres) {
  const double mm = metres * 1000.0;
  const double whole = std::round(mm);
  return std::abs(mm - whole) <= 1e-6 && std::fmod(whole, 2.0) == 0.0;
}

}  // namespace

const char* toString(GainMethod m) {
  switch (m) {
    case GainMethod::kGraph:
      return "graph";
    case GainMethod::kUnknown:
      return "unknown";
  }
  return "invalid";
}

const char* toString(CrossingRule r) {
  switch (r) {
    case CrossingRule::kNearest:
      return "nearest";
    case CrossingRule::kFirstInOrder:
      return "first_in_order";
    case CrossingRule::kAny:
      return "any";
  }
  return "invalid";
}

const char* toString(EdgePassability p) {
  switch (p) {
    case EdgePassability::kBoth:
      return "both";
    case EdgePassability::kAtLeastOne:
      return "at_least_one";
  }
  return "invalid";
}

GainMethod parseGainMethod(const std::string& name) {
  if (name == "graph") return GainMethod::kGraph;
  if (name == "unknown") return GainMethod::kUnknown;
  throw ConfigError("gain.method ('" + name + "') must be one of: graph, unknown");
}

CrossingRule parseCrossingRule(const std::string& name) {
  if (name == "nearest") return CrossingRule::kNearest;
  if (name == "first_in_order") return CrossingRule::kFirstInOrder;
  if (name == "any") return CrossingRule::kAny;
  throw ConfigError("gain.crossing_rule ('" + name +
                    "') must be one of: nearest, first_in_order, any");
}

EdgePassability parseEdgePassability(const std::string& name) {
  if (name == "both") return EdgePassability::kBoth;
  if (name == "at_least_one") return EdgePassability::kAtLeastOne;
  throw ConfigError("gain.edge_passability ('" + name + "') must be one of: both, at_least_one");
}

void RankingConfig::validate() const {
  ConfigChecker c("gain.ranking");
  c.nonNegative("min_gain_range_m", min_gain_range_m);
  c.positive("direction_coeff", direction_coeff);
  c.positive("degressive_coeff", degressive_coeff);
  c.nonNegative("surround_range_m", surround_range_m);
  c.inRange("density_coeff", density_coeff, 0.0, 10.0);
  c.positive("dtw_log_floor", dtw_log_floor);
  c.throwIfAny();
}

bool RankingConfig::operator==(const RankingConfig& o) const {
  return min_gain_range_m == o.min_gain_range_m && direction_coeff == o.direction_coeff &&
         degressive_coeff == o.degressive_coeff && surround_range_m == o.surround_range_m &&
         density_coeff == o.density_coeff && dtw_log_floor == o.dtw_log_floor;
}

void GainConfig::validate() const {
  ConfigChecker c("gain");
  c.require(method == GainMethod::kGraph || method == GainMethod::kUnknown,
            "method must be graph or unknown");
  c.inRange("range_m", range_m, 1e-3, kMaxRange);
  c.inRange("slab_below_m", slab_below_m, 0.0, kMaxRange);
  c.inRange("slab_above_m", slab_above_m, 0.0, kMaxRange);
  c.inRange("cell_size_m", cell_size_m, 0.0, 100.0);
  if (std::isfinite(cell_size_m) && cell_size_m > 0.0) {
    c.require(isEvenMillimetres(cell_size_m),
              "cell_size_m (" + std::to_string(cell_size_m) +
                  ") must be 0 (map resolution) or an even whole number of millimetres");
  }
  c.require(crossing_rule == CrossingRule::kNearest ||
                crossing_rule == CrossingRule::kFirstInOrder || crossing_rule == CrossingRule::kAny,
            "crossing_rule must be nearest, first_in_order or any");
  c.require(edge_passability == EdgePassability::kBoth ||
                edge_passability == EdgePassability::kAtLeastOne,
            "edge_passability must be both or at_least_one");
  c.inRange("known_cell_weight", known_cell_weight, 0.0, 1.0);
  c.inRange("hull_wall_radius_m", hull_wall_radius_m, 0.0, 5.0);
  c.require(hull_wall_radius_m == 0.0 || clip_to_window || !std::isfinite(hull_wall_radius_m),
            "hull_wall_radius_m above 0 needs clip_to_window: the walls are read over the "
            "sliding window");
  c.require(known_cell_weight == 1.0 || clip_to_window || !std::isfinite(known_cell_weight),
            "known_cell_weight below 1 needs clip_to_window: the known cells are read over the "
            "sliding window");
  c.inRange("min_effective_gain", min_effective_gain, 0.0, 1e9);
  c.inRange("vertical_fov_deg", vertical_fov_deg, 0.0, 179.0);
  c.positive("window_half_extent_m.x", window_half_extent_m.x());
  c.positive("window_half_extent_m.y", window_half_extent_m.y());
  c.positive("window_half_extent_m.z", window_half_extent_m.z());
  c.throwIfAny();
  ranking.validate();
}

bool GainConfig::operator==(const GainConfig& o) const {
  return method == o.method && range_m == o.range_m && slab_below_m == o.slab_below_m &&
         slab_above_m == o.slab_above_m && cell_size_m == o.cell_size_m &&
         crossing_rule == o.crossing_rule && edge_passability == o.edge_passability &&
         known_cell_weight == o.known_cell_weight &&
         beyond_window_passable == o.beyond_window_passable &&
         hull_wall_radius_m == o.hull_wall_radius_m && min_effective_gain == o.min_effective_gain &&
         vertical_fov_deg == o.vertical_fov_deg &&
         reproduce_dsvp_fov_bug == o.reproduce_dsvp_fov_bug && clip_to_window == o.clip_to_window &&
         window_half_extent_m == o.window_half_extent_m && ranking == o.ranking;
}

}  // namespace gg::gain
