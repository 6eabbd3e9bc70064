#ifndef GG_HULL_HULL_CONFIG_H_
#define GG_HULL_HULL_CONFIG_H_

#include <array>
#include <cstddef>
#include <string>

#include "gg/common/exploration_tree.h"

namespace gg::hull {

/// Label precedence used wherever several hull input points merge into one (down-sampling and
/// millimetre snapping): element 0 has the highest precedence. Must be a permutation of the
/// four labels.
using LabelPrecedence = std::array<PointLabel, 4>;

/// Ranks of the four labels under a precedence, indexed by the label's value: the label at
/// precedence position 0 gets rank 3 (wins every merge), the last one rank 0.
/// @pre `precedence` is a permutation of the four labels (HullConfig::validate checks it).
std::array<int, 4> precedenceRanks(const LabelPrecedence& precedence);

/// The rank of `label` in a table from precedenceRanks(); -1 for a value outside the enum, so a
/// corrupt label never wins a merge and never indexes out of bounds.
inline int labelRank(const std::array<int, 4>& ranks, PointLabel label) {
  const auto v = static_cast<std::size_t>(label);
  return v < ranks.size() ? ranks[v] : -1;
}

/// How the narrow-gap filter measures a run of passable hull vertices (YAML
/// `hull.narrow_gap_measure`); see narrow_gap_filter.h.
enum class NarrowGapMeasure {
  /// "opening" (default): the straight distance between the two obstacle vertices that flank the
  /// run, i.e. the width of the doorway the robot would pass through (a run that wraps around
  /// the hull, longer than the rest of the ring, is no doorway and is measured by its chain).
  kOpening,
  /// "chain": the length of the polygon chain between those two vertices (the run's edges plus
  /// the two edges joining it to them), an upper bound on the opening.
  kChain
};

/// Name of a measure ("opening", "chain").
const char* toString(NarrowGapMeasure m);
/// Parses a measure name. @throws gg::ConfigError naming `hull.narrow_gap_measure` and the
/// accepted values.
NarrowGapMeasure parseNarrowGapMeasure(const std::string& name);

/// Parameters of the concave hull P_ch (the paper's §III: V_ch, chi-shape, narrow-gap filter).
///
/// "Robot size" in the paper is taken as the robot's diameter: the foundation's default robot is
/// a 0.3 m radius cylinder (or a 0.6 x 0.6 m box), so robot size = 0.6 m and both lengths below
/// default to 2 x 0.6 m = 1.2 m. Use forRobotSize() to derive them for another robot.
struct HullConfig {
  /// Edge of the square down-sampling cells (m); 0 disables down-sampling. Cells are aligned with
  /// the world origin (cell index = floor(coordinate / downsample_cell)).
  double downsample_cell = 0.5;
  /// Merge precedence; default occupied > beyond-window > unknown > successful, so evidence of an
  /// obstacle is never hidden by a node that reached the same cell.
  LabelPrecedence label_precedence = {PointLabel::kOccupied, PointLabel::kBeyondWindow,
                                      PointLabel::kUnknown, PointLabel::kSuccessful};
  /// The chi-shape length R (m): boundary edges strictly longer than R are eroded. The paper sets
  /// R = 2 x robot size. Rounded to whole millimetres, like the points.
  double max_edge_length = 1.2;
  /// Runs of passable hull vertices whose length under `narrow_gap_measure` (see
  /// narrow_gap_filter.h) is strictly shorter than this (m) are marked blocked. The paper uses
  /// 2 x robot size.
  double narrow_gap_length = 1.2;
  /// One hull per storey (issue #23): only V_ch points within this height (m) of the root's
  /// enter the hull, so a deck above or below the robot never closes or opens one of its edges.
  /// 0 = every point (the official code's single 2-D hull). The default, twice the body's top
  /// (ground clearance + body height) of the default robot, keeps a ramp's and a sloped field's
  /// points and drops a deck 2 m or more away.
  double storey_band_m = 1.2;
  /// What the narrow-gap filter measures: the opening between the flanking obstacle vertices
  /// (default) or the chain between them.
  NarrowGapMeasure narrow_gap_measure = NarrowGapMeasure::kOpening;

  /// Defaults with R and the narrow-gap length set to 2 x `robot_size` (the robot's diameter, m).
  static HullConfig forRobotSize(double robot_size);

  /// Throws gg::ConfigError naming every invalid field: a negative, NaN or sub-millimetre (but
  /// non-zero) down-sampling cell, R not in [0.001, kMaxHullCoordinate] m, a gap length not in
  /// [0, kMaxHullCoordinate] m (0 turns the filter off), a measure outside the enum, or a
  /// precedence that is not a permutation of the four labels.
  void validate() const;
  bool operator==(const HullConfig& o) const;
  bool operator!=(const HullConfig& o) const { return !(*this == o); }
};

}  // namespace gg::hull

#endif  // GG_HULL_HULL_CONFIG_H_
