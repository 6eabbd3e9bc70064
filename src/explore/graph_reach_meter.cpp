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
      marked_(floor.cells.size(), 0),
      reached_per_storey_(floor.storeys.size(), 0) {}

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
        const std::int32_t first = f.column_first[f.index(i, j)];
        if (first < 0) continue;
        const Vec2 xy = grid.cellCenter(world::Index3(i, j, 0)).head<2>();
        if ((ground.head<2>() - xy).norm() > radius_) continue;
        // Every cell of the column (one per storey) on the node's ground.
        for (std::int32_t c = first; c >= 0; c = f.next_in_column[c]) {
          if (marked_[c] != 0 || std::abs(ground.z() - f.cells[c].ground) > step_) continue;
          marked_[c] = 1;
          ++reached_;
          ++reached_per_storey_[f.cells[c].storey];
        }
      }
    }
  }
  seen_ = std::max(seen_, nodes.size());
}

double GraphReachMeter::storeyFraction(int storey) const {
  const std::size_t cells = floor_->storeys.at(storey).cells;
  return cells == 0 ? 0.0 : static_cast<double>(reached_per_storey_[storey]) / cells;
}

double GraphReachMeter::fraction() const {
  return floor_->reachable_cells == 0 ? 0.0
                                      : static_cast<double>(reached_) / floor_->reachable_cells;
}

}  // namespace gg::explore
