#ifndef GG_GAIN_GAIN_CONFIG_H_
#define GG_GAIN_GAIN_CONFIG_H_

#include <string>

#include "gg/common/types.h"

namespace gg::gain {

/// Which volumetric gain scores a viewpoint (YAML `gain.method`).
enum class GainMethod {
  kGraph,   ///< "graph": the paper's Graph Gain, counted against the concave hull P_ch.
  kUnknown  ///< "unknown": DSVP's unknown-voxel gain with ray casts in the OctoMap.
};

/// Which hull edge decides a cell when the segment viewpoint -> cell meets several (Graph Gain).
enum class CrossingRule {
  kNearest,  ///< "nearest": the crossing nearest the viewpoint (physically right; default).
  /// "first_in_order": the crossed edge of smallest index decides. Keeps Algorithm 4's
  /// dependence on the polygon's indexing, but with the project's closed crossing test,
  /// boundary-cell rule and exit rule, so it is not Algorithm 4 literally (graph_gain.h).
  kFirstInOrder,
  kAny  ///< "any": any passable crossed edge (the official Graph Gain code).
};

/// When a hull edge lets the robot's view through (Graph Gain).
enum class EdgePassability {
  kBoth,       ///< "both": both endpoints passable (Algorithm 4; default).
  kAtLeastOne  ///< "at_least_one": one passable endpoint suffices (the paper's Fig. 6 caption).
};

/// Name of a method ("graph", "unknown").
const char* toString(GainMethod m);
/// Name of a crossing rule ("nearest", "first_in_order", "any").
const char* toString(CrossingRule r);
/// Name of a passability rule ("both", "at_least_one").
const char* toString(EdgePassability p);
/// Parses a method name. @throws gg::ConfigError naming `gain.method` and the accepted values.
GainMethod parseGainMethod(const std::string& name);
/// Parses a crossing rule name. @throws gg::ConfigError naming `gain.crossing_rule`.
CrossingRule parseCrossingRule(const std::string& name);
/// Parses a passability name. @throws gg::ConfigError naming `gain.edge_passability`.
EdgePassability parseEdgePassability(const std::string& name);

/// DSVP's exploration gain (`DualStateGraph::getGain`): how per-node volumetric gains become the
/// path scores that pick the goal. Defaults are DSVP's indoor values.
struct RankingConfig {
  double min_gain_range_m = 3.0;  ///< kMinGainRange: nodes nearer the robot score 0.
  double direction_coeff = 0.2;   ///< kDirectionCoeff: gain /= ln(direction_coeff * DTW).
  double degressive_coeff = 0.3;  ///< kDegressiveCoeff: gain *= degressive_coeff / path length.
  double surround_range_m = 4.0;  ///< kSurroundRange: radius of the node-density count.
  double density_coeff = 0.1;     ///< gain *= exp(density_coeff * N) (DSVP hard-codes 0.1).
  /// Guard of the branch-similarity divisor: ln(direction_coeff * DTW) is replaced by
  /// max(ln(direction_coeff * DTW), dtw_log_floor), so the divisor is never <= 0 nor near 0.
  /// With the default 1, branches with direction_coeff * DTW <= e count as fully similar.
  double dtw_log_floor = 1.0;

  /// Throws gg::ConfigError naming every invalid field (prefix `gain.ranking`).
  void validate() const;
  bool operator==(const RankingConfig& o) const;
  bool operator!=(const RankingConfig& o) const { return !(*this == o); }
};

/// Parameters of the gain module (YAML section `gain`). Defaults are DSVP's indoor values.
///
/// Both methods count cells on the global map grid (cell centres at (i + 1/2) * size, i.e.
/// OctoMap's key grid), within `range_m` of the viewpoint, in DSVP's z slab
/// [z - slab_below_m, z + slab_above_m) at the map resolution, clipped to the sliding window
/// [root - window_half_extent_m, root + window_half_extent_m). A count below
/// `min_effective_gain` voxels of the map resolution gives 0, for both methods alike.
struct GainConfig {
  GainMethod method = GainMethod::kGraph;  ///< `method`: graph | unknown.
  double range_m = 5.0;                    ///< DSVP kGainRange (m).
  double slab_below_m = 0.4;               ///< DSVP kGainRangeZMinus (m).
  double slab_above_m = 0.4;               ///< DSVP kGainRangeZPlus (m).
  /// Graph Gain's xy cell edge (m); 0 uses the map resolution. Must be an even whole number of
  /// millimetres, so that cell centres lie exactly on the millimetre lattice of the hull.
  double cell_size_m = 0.0;
  CrossingRule crossing_rule = CrossingRule::kNearest;        ///< `crossing_rule`.
  EdgePassability edge_passability = EdgePassability::kBoth;  ///< `edge_passability`.
  /// Graph Gain: what a counted cell that the map already knows (its voxel at the robot's
  /// sensor height is free or occupied) is worth, in [0, 1]. 1 (the paper): every cell outside
  /// the hull counts, whatever the map knows of it; 0: only cells the map has not observed
  /// count. The map is read once per planning iteration into a 2-D raster of the window
  /// (GainContext::known), so the gain stays geometry plus O(1) lookups. Below 1 it needs
  /// `clip_to_window`.
  double known_cell_weight = 1.0;
  /// Graph Gain: whether a hull vertex labelled beyond_window lets the view through, as
  /// successful and unknown vertices do. The paper's Algorithm 4 blocks it (false): the
  /// window's edge then acts as an obstacle.
  bool beyond_window_passable = false;
  /// Graph Gain: map walls in the hull. The map's occupied columns (at the robot's sensor
  /// height) within this distance (m, x/y) of a V_ch point join V_ch as occupied points, so the
  /// hull runs along the walls the map knows, not only where an extension happened to fail, and
  /// a wall blocks the view beyond it. 0 (the paper): V_ch is the graph and its failures alone.
  /// Above 0 it needs `clip_to_window` (the columns are read over the window).
  double hull_wall_radius_m = 0.0;
  double min_effective_gain = 10.0;  ///< DSVP kMinEffectiveGain (voxels of the map resolution).
  double vertical_fov_deg = 30.0;    ///< Unknown Gain: the LiDAR's vertical field of view.
  /// Unknown Gain: reproduce DSVP's misplaced bracket, `fabs(dz < rho * tan(fov / 2))`, which
  /// only rejects voxels above the cone and accepts every voxel below the viewpoint.
  bool reproduce_dsvp_fov_bug = false;
  bool clip_to_window = true;  ///< Count only cells inside the sliding window.
  /// Half extent of the sliding window around the root (DSVP's local box, m).
  Vec3 window_half_extent_m = Vec3(15.0, 15.0, 5.0);
  RankingConfig ranking;  ///< `ranking`: the exploration gain.

  /// Throws gg::ConfigError naming every invalid field (prefix `gain`).
  void validate() const;
  bool operator==(const GainConfig& o) const;
  bool operator!=(const GainConfig& o) const { return !(*this == o); }
};

}  // namespace gg::gain

#endif  // GG_GAIN_GAIN_CONFIG_H_
