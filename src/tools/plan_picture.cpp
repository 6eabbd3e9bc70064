#include "plan_picture.h"

#include <cmath>

#include "gg/io/canvas.h"

namespace gg::tools {

io::RgbImage drawPlan(const map::OccupancyMap& map, const ExplorationTree& tree,
                      const hull::LabeledPolygon& hull, const std::vector<Vec3>& path,
                      double half_extent_m, double pixels_per_m) {
  const Vec3 root = tree.nodes.empty() ? Vec3::Zero() : tree.nodes[tree.root].position;
  const Vec2 lo = root.head<2>() - Vec2::Constant(half_extent_m);
  const Vec2 hi = root.head<2>() + Vec2::Constant(half_extent_m);
  io::Canvas canvas(lo, hi, pixels_per_m, {150, 150, 165});
  const double res = map.resolution();
  for (double x = (std::floor(lo.x() / res) + 0.5) * res; x < hi.x(); x += res) {
    for (double y = (std::floor(lo.y() / res) + 0.5) * res; y < hi.y(); y += res) {
      const CellState s = map.cellState(Vec3(x, y, root.z()));
      if (s == CellState::kUnknown) continue;
      canvas.fillSquare(Vec2(x, y), res,
                        s == CellState::kFree ? io::Rgb{238, 238, 238} : io::Rgb{45, 45, 45});
    }
  }
  for (const auto& [a, b] : tree.edges) {
    canvas.line(tree.nodes[a].position.head<2>(), tree.nodes[b].position.head<2>(),
                {120, 150, 220});
  }
  for (const ExpansionFailure& f : tree.failures) {
    const io::Rgb c = f.label == PointLabel::kOccupied  ? io::Rgb{220, 50, 50}
                      : f.label == PointLabel::kUnknown ? io::Rgb{240, 160, 0}
                                                        : io::Rgb{150, 60, 200};
    canvas.dot(f.position.head<2>(), 1.2, c);
  }
  for (const TreeNode& n : tree.nodes) canvas.dot(n.position.head<2>(), 2.0, {40, 80, 200});
  // The hull is in the map frame (ExplorationRanker::lastHull).
  const Vec2 frame = map.frameOrigin().head<2>();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const std::size_t j = (i + 1) % hull.size();
    if (hull.size() > 1) {
      canvas.line(hull.vertices[i] + frame, hull.vertices[j] + frame, {0, 160, 0}, 2.0);
    }
    if (hull.blocked[i]) canvas.dot(hull.vertices[i] + frame, 2.5, {0, 0, 0});
  }
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    canvas.line(path[k].head<2>(), path[k + 1].head<2>(), {220, 0, 200}, 3.0);
  }
  if (!tree.nodes.empty()) canvas.dot(root.head<2>(), 4.0, {0, 0, 0});
  return canvas.image();
}

}  // namespace gg::tools
