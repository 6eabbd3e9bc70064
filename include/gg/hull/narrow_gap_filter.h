#ifndef GG_HULL_NARROW_GAP_FILTER_H_
#define GG_HULL_NARROW_GAP_FILTER_H_

#include "gg/hull/labeled_polygon.h"

namespace gg::hull {

/// The paper's hull-vertex filter: openings too narrow for the robot are marked blocked.
///
/// A *run* is a maximal cyclic sequence of consecutive vertices labelled successful or unknown;
/// the vertices around it (occupied or beyond-window) delimit it. The *length of a run* is the
/// length of the polygon chain from the delimiter just before the run to the delimiter just
/// after it, i.e. the run's edges plus the two edges that join it to its delimiters. When that
/// length is strictly less than `narrow_gap_length`, every vertex of the run gets blocked = 1;
/// all other vertices get blocked = 0. Vertices, labels and order are never changed, so the
/// polygon stays simple.
///
/// Why this length: the paper filters runs whose "spacing is too narrow for the robot to pass".
/// What the robot would pass through is the opening between the two non-passable vertices that
/// flank the run, and the chain between them is at least as long as the straight gap between
/// them. So a run is blocked only when even that upper bound on the gap is below the threshold,
/// and a single passable vertex between two far-apart obstacles is not blocked (the length of
/// a run measured between its own first and last vertex would be 0 there).
///
/// Runs are cyclic (a run may wrap past index 0). With a single delimiter the run's chain starts
/// and ends at it; with none (every vertex passable) the whole polygon is one run whose length is
/// the perimeter. Degenerate polygons follow the same cyclic rule: a segment's perimeter is twice
/// its length, a single vertex's is 0. `narrow_gap_length == 0` blocks nothing. O(n).
void filterNarrowGaps(LabeledPolygon& polygon, double narrow_gap_length);

}  // namespace gg::hull

#endif  // GG_HULL_NARROW_GAP_FILTER_H_
