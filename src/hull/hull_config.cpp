#include "gg/hull/hull_config.h"

#include <cstddef>

#include "gg/common/config_checks.h"
#include "gg/common/error.h"
#include "gg/hull/site_point.h"

namespace gg::hull {

std::array<int, 4> precedenceRanks(const LabelPrecedence& precedence) {
  std::array<int, 4> ranks{};
  for (std::size_t i = 0; i < precedence.size(); ++i) {
    ranks[static_cast<std::size_t>(precedence[i])] = static_cast<int>(precedence.size() - 1 - i);
  }
  return ranks;
}

const char* toString(NarrowGapMeasure m) {
  switch (m) {
    case NarrowGapMeasure::kOpening:
      return "opening";
    case NarrowGapMeasure::kChain:
      return "chain";
  }
  return "invalid";
}

NarrowGapMeasure parseNarrowGapMeasure(const std::string& name) {
  if (name == "opening") return NarrowGapMeasure::kOpening;
  if (name == "chain") return NarrowGapMeasure::kChain;
  throw ConfigError("hull.narrow_gap_measure ('" + name + "') must be one of: opening, chain");
}

HullConfig HullConfig::forRobotSize(double robot_size) {
  HullConfig c;
  c.max_edge_length = 2.0 * robot_size;
  c.narrow_gap_length = 2.0 * robot_size;
  return c;
}

void HullConfig::validate() const {
  ConfigChecker c("hull");
  c.nonNegative("downsample_cell", downsample_cell);
  // Cells finer than the millimetre snapping would only be undone by it.
  c.require(!(downsample_cell > 0.0 && downsample_cell < 1e-3),
            "downsample_cell must be 0 (off) or >= 0.001 m");
  c.inRange("max_edge_length", max_edge_length, 1e-3, kMaxHullCoordinate);
  c.inRange("narrow_gap_length", narrow_gap_length, 0.0, kMaxHullCoordinate);
  c.inRange("storey_band_m", storey_band_m, 0.0, kMaxHullCoordinate);
  c.require(narrow_gap_measure == NarrowGapMeasure::kOpening ||
                narrow_gap_measure == NarrowGapMeasure::kChain,
            "narrow_gap_measure must be opening or chain");
  std::array<int, 4> seen{};
  bool in_range = true;
  for (PointLabel l : label_precedence) {
    const auto v = static_cast<std::size_t>(l);
    if (v < seen.size()) {
      ++seen[v];
    } else {
      in_range = false;
    }
  }
  c.require(in_range && seen == std::array<int, 4>{1, 1, 1, 1},
            "label_precedence must list each of successful, occupied, unknown, beyond_window "
            "exactly once");
  c.throwIfAny();
}

bool HullConfig::operator==(const HullConfig& o) const {
  return downsample_cell == o.downsample_cell && label_precedence == o.label_precedence &&
         max_edge_length == o.max_edge_length && narrow_gap_length == o.narrow_gap_length &&
         narrow_gap_measure == o.narrow_gap_measure && storey_band_m == o.storey_band_m;
}

}  // namespace gg::hull
