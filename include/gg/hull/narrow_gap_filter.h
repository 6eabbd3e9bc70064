#ifndef GG_HULL_NARROW_GAP_FILTER_H_
#define GG_HULL_NARROW_GAP_FILTER_H_

#include "gg/hull/hull_config.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::hull {

/// The paper's hull-vertex filter: openings too narrow for the robot are marked blocked.
///
/// A *run* is a maximal cyclic sequence of consecutive vertices labelled successful or unknown;
/// the vertices around it (occupied or beyond-window, the *obstacle vertices*) flank it. A run
/// whose length is strictly less than `narrow_gap_length` gets blocked = 1 on every vertex; all
/// other vertices get blocked = 0. Vertices, labels and order are never changed (the paper
/// "discards" the run; relabelling keeps the polygon simple). The length of a run with two
/// distinct flanking obstacle vertices a (before it) and b (after it) is, by `measure`:
/// - kOpening (default): |b - a|, the straight opening between the two obstacles. This is what
///   the robot has to pass through: a 1.0 m doorway stays 1.0 m wide however far the run's own
///   vertices bulge out of the line a-b (the chain rule measures 1.56 m for a single vertex
///   0.6 m off the middle of a 1.0 m doorway, and so keeps that doorway open for a 1.2 m robot
///   clearance).
/// - kChain: the length of the polygon chain a -> run -> b, i.e. the run's edges plus the two
///   edges that join it to a and b. It is never shorter than the opening, so it blocks a subset
///   of what kOpening blocks.
///
/// Both rules measure between the obstacle vertices rather than between the run's own first and
/// last vertex: a single passable vertex between two far-apart obstacles has an own extent of 0
/// and must not be blocked.
///
/// The opening is a doorway only for a run on the short side of the ring: a run whose chain is
/// longer than the rest of the perimeter wraps around the hull, and its two flanking obstacle
/// vertices are the ends of one obstacle (say a 0.5 m pillar on an otherwise open hull), not
/// the posts of a doorway; the segment between them runs along the obstacle, and measuring it
/// would block the whole frontier. Such a run is measured by its chain under both rules.
/// Likewise without two distinct obstacle vertices there is no opening: with one (the run
/// starts and ends at it) or none (every vertex is passable; the whole polygon is one run) both
/// rules measure the chain, which is then the perimeter, so only a hull smaller than the robot
/// is blocked.
/// Runs are cyclic (a run may wrap past index 0). Degenerate polygons follow the same rule: a
/// segment's perimeter is twice its length, a single vertex's is 0. `narrow_gap_length == 0`
/// blocks nothing. O(n).
void filterNarrowGaps(LabeledPolygon& polygon, double narrow_gap_length, NarrowGapMeasure measure);

}  // namespace gg::hull

#endif  // GG_HULL_NARROW_GAP_FILTER_H_
