#include "gg/explore/graph_reach_meter.h"

#include <algorithm>
#include <cmath>

namespace gg::explore {

GraphReachMeter::GraphReachMeter(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                                 double sensor_height, double step, double radius)
    : truth_(&truth),
      floor_(&floor),
      sensor_height_(sensor_height),
      step_(step),
      radius_(radius),
      marked_(floor.reachable.size(), 0) {}

void GraphReachMeter::addNodes(const std::vector<Vec3>& nodes, std::size_t from) {
  const world::DenseGrid& grid = truth_->grid();
  const double res = grid.resolution();
  const world::FloorAnalysis& f = *floor_;
  for (std::size_t k = from; k < nodes.size(); ++k) {
    const Vec3 ground = nodes[k] - Vec3(0.0, 0.0, sensor_height_);
    // The columns whose centres can lie within the radius, clipped to the floor's grid; the
    // exact test is graphReach()'s, on the same cell centres, so both count the same columns.
    const Vec3 lo = grid.cellCenter(world::Index3(0, 0, 0));
    const int i0 = std::max(0, static_cast<int>(std::floor((ground.x() - radius_ - lo.x()) / res)));
    const int i1 =
        std::min(f.nx - 1, static_cast<int>(std::ceil((ground.x() + radius_ - lo.x()) / res)));
    const int j0 = std::max(0, static_cast<int>(std::floor((ground.y() - radius_ - lo.y()) / res)));
    const int j1 =
        std::min(f.ny - 1, static_cast<int>(std::ceil((ground.y() + radius_ - lo.y()) / res)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const std::size_t c = f.index(i, j);
        if (!f.reachable[c] || marked_[c] != 0) continue;
        const Vec2 xy = grid.cellCenter(world::Index3(i, j, 0)).head<2>();
        if ((ground.head<2>() - xy).norm() <= radius_ &&
            std::abs(ground.z() - f.ground[c]) <= step_) {
          marked_[c] = 1;
          ++reached_;
        }
      }
    }
  }
  seen_ = std::max(seen_, nodes.size());
}

double GraphReachMeter::fraction() const {
  return floor_->reachable_cells == 0 ? 0.0
                                      : static_cast<double>(reached_) / floor_->reachable_cells;
}

}  // namespace gg::explore
