#ifndef GG_HULL_HULL_BUILDER_H_
#define GG_HULL_HULL_BUILDER_H_

#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/hull/hull_config.h"
#include "gg/hull/hull_input.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::hull {

/// The filtered concave hull P_ch of an exploration tree (the paper's §III).
///
/// Steps, each exposed for testing: collectHullPoints() (V_ch = nodes + failure records, in 2-D),
/// downsample(), snapSites() (integer millimetres, duplicates merged by label precedence),
/// delaunay(), chiShape() with R = `config.max_edge_length`, then filterNarrowGaps() with
/// `config.narrow_gap_length` and `config.narrow_gap_measure`.
///
/// The result's vertices are the hull's sites in metres (each is a down-sampled input point
/// rounded to the millimetre), counter-clockwise from the lexicographically smallest vertex, with
/// the sites' labels. Every usable down-sampled point lies inside it or on it. The result is a
/// function of the set of input points: permuting the input never changes it.
///
/// Degenerate input never throws; it gives fewer than 3 vertices: no usable point → empty; one
/// distinct site → that point; two distinct sites, or any number of collinear ones → the segment
/// between the two extreme sites (lexicographically smallest first; the labels of the sites
/// between them do not appear in the polygon).
///
/// @throws gg::ConfigError when `config` is invalid (HullConfig::validate()).
/// Thread-safe. O(n log n).
LabeledPolygon buildHull(const ExplorationTree& tree, const HullConfig& config);

/// The same pipeline on already collected V_ch points (from downsample() on).
LabeledPolygon buildHull(const std::vector<HullPoint>& points, const HullConfig& config);

/// Assembles the polygon of a chi-shape ring (site ids) with the sites' positions in metres and
/// labels; `blocked` is all 0 (run filterNarrowGaps() next).
LabeledPolygon makeLabeledPolygon(const HullSites& sites, const std::vector<int>& ring);

}  // namespace gg::hull

#endif  // GG_HULL_HULL_BUILDER_H_
