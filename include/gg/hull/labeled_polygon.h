#ifndef GG_HULL_LABELED_POLYGON_H_
#define GG_HULL_LABELED_POLYGON_H_

#include <cstdint>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"

namespace gg::hull {

/// The filtered concave hull P_ch: a simple polygon whose vertices are hull input points.
///
/// Vertices are in counter-clockwise order without a repeated closing vertex. `labels[i]` is
/// the label of vertex i; `blocked[i]` is 1 where the narrow-gap filter found vertex i in a run
/// of successful/unknown vertices too narrow for the robot (the vertex keeps its label, but
/// counts as not passable). Fewer than 3 vertices describe a degenerate hull (empty, a point or
/// a segment) that the gain computation handles explicitly.
struct LabeledPolygon {
  std::vector<Vec2> vertices;
  std::vector<PointLabel> labels;
  std::vector<std::uint8_t> blocked;

  std::size_t size() const { return vertices.size(); }
  /// A vertex lets the robot through when it is successful or unknown and not blocked.
  bool passable(std::size_t i) const {
    return blocked[i] == 0 &&
           (labels[i] == PointLabel::kSuccessful || labels[i] == PointLabel::kUnknown);
  }
};

}  // namespace gg::hull

#endif  // GG_HULL_LABELED_POLYGON_H_
