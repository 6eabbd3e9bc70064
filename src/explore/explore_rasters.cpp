// The top-view rasters of `graphgain explore`: the ground truth and the robot's map, one pixel
// per ground-truth column, for the whole run (top/) and for each snapshot. A world of several
// storeys gets one raster per storey, because one column then holds several floors and a single
// picture would show the deck above and the floor below it in the same pixel.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "gg/explore/explore_output.h"

namespace gg::explore {

namespace {

using Column = world::FloorAnalysis::Column;

// Whether `storey` selects one storey's view: only in a world of several, and only a storey it has.
bool onePerStorey(const world::FloorAnalysis& floor, int storey) {
  return floor.storeys.size() > 1 && storey >= 0 &&
         static_cast<std::size_t>(storey) < floor.storeys.size() &&
         floor.storey_columns.size() == floor.storeys.size();
}

io::RgbImage blank(const world::FloorAnalysis& floor, std::uint8_t grey) {
  io::RgbImage img;
  img.width = floor.nx;
  img.height = floor.ny;
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, grey);
  return img;
}

}  // namespace

io::RgbImage truthRaster(const world::GroundTruth& /*truth*/, const world::FloorAnalysis& floor,
                         int storey) {
  const bool one = onePerStorey(floor, storey);
  io::RgbImage img = blank(floor, 30);
  for (int j = 0; j < floor.ny; ++j) {
    for (int i = 0; i < floor.nx; ++i) {
      const std::size_t id = floor.index(i, j);
      const int row = floor.ny - 1 - j;
      const bool reachable = one ? floor.storeyCell(id, storey) >= 0 : floor.reachable[id] != 0;
      const Column column = one ? floor.storey_columns[storey][id] : floor.columns[id];
      if (reachable) {
        img.set(i, row, 170, 220, 170);
      } else if (column == Column::kObstacle) {
        img.set(i, row, 90, 90, 90);
      } else if (column == Column::kFloor) {
        img.set(i, row, 215, 215, 215);
      }
    }
  }
  return img;
}

io::RgbImage mapRaster(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                       const map::OccupancyMap& map, const map::RobotConfig& robot, int storey) {
  const bool one = onePerStorey(floor, storey);
  io::RgbImage img = blank(floor, 128);
  for (int j = 0; j < floor.ny; ++j) {
    for (int i = 0; i < floor.nx; ++i) {
      const std::size_t id = floor.index(i, j);
      // The voxel at sensor height above the column's ground: the slab observed coverage counts.
      // Where the column has no reachable ground (of the storey, for one storey's view) the
      // ground is the start's floor (the storey's mean ground).
      double ground = floor.start_ground_z;
      if (one) {
        const std::int32_t c = floor.storeyCell(id, storey);
        ground = c >= 0 ? floor.cells[c].ground : floor.storeys[storey].mean_ground;
      } else if (std::isfinite(floor.ground[id])) {
        ground = floor.ground[id];
      }
      Vec3 p = truth.grid().cellCenter(world::Index3(i, j, 0));
      p.z() = map.groundLevel(ground) + robot.sensor_height;
      const CellState s = map.cellState(p);
      const int row = floor.ny - 1 - j;
      if (s == CellState::kFree) img.set(i, row, 255, 255, 255);
      if (s == CellState::kOccupied) img.set(i, row, 0, 0, 0);
    }
  }
  return img;
}

std::vector<int> sampleStoreys(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                               const map::RobotConfig& robot, const ExploreResult& r) {
  std::vector<int> out;
  if (floor.storeys.size() < 2) return out;
  out.reserve(r.trajectory.size());
  for (const TrajectorySample& t : r.trajectory) {
    out.push_back(world::storeyUnder(truth, floor, t.sensor, robot.sensor_height));
  }
  return out;
}

}  // namespace gg::explore
