#include "gg/world/reachability.h"

#include <cmath>
#include <deque>
#include <limits>
#include <sstream>

#include "gg/common/error.h"

namespace gg::world {
namespace {

bool solid(CellState s) { return s != CellState::kFree; }

class FloorSearch {
 public:
  FloorSearch(const DenseGrid& grid, const map::RobotConfig& robot)
      : grid_(grid), robot_(robot), res_(grid.resolution()), tol_(0.5 * grid.resolution()) {
    const int reach = static_cast<int>(std::floor(robot.footprintRadius() / res_ + 1e-9));
    const double r2 = robot.footprintRadius() * robot.footprintRadius() + 1e-9;
    for (int dj = -reach; dj <= reach; ++dj) {
      for (int di = -reach; di <= reach; ++di) {
        if ((di * di + dj * dj) * res_ * res_ <= r2) footprint_.emplace_back(di, dj);
      }
    }
  }

  // Ground under column (i, j) within +-(max_step + tol) of ref: the top of the first solid cell
  // going down. NaN when the column is free throughout (a drop), +inf when it is solid at the top.
  double columnGround(int i, int j, double ref) const {
    const double reach = robot_.max_step + tol_;
    const int ktop = grid_.globalIndex(Vec3(0, 0, ref + reach)).z() - grid_.origin().z();
    const int kbot = grid_.globalIndex(Vec3(0, 0, ref - reach)).z() - grid_.origin().z();
    for (int k = ktop; k >= kbot; --k) {
      if (solid(grid_.atOr(Index3(i, j, k), CellState::kFree))) {
        if (k == ktop) return std::numeric_limits<double>::infinity();
        return grid_.cellMin(Index3(i, j, k)).z() + res_;
      }
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  // Ground of the robot standing at column (i, j), or NaN when it cannot stand there.
  double standAt(int i, int j, double ref) const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& [di, dj] : footprint_) {
      const int fi = i + di, fj = j + dj;
      if (fi < 0 || fj < 0 || fi >= grid_.dims().x() || fj >= grid_.dims().y()) return kNo;
      const double g = columnGround(fi, fj, ref);
      if (!std::isfinite(g)) return kNo;
      lo = std::min(lo, g);
      hi = std::max(hi, g);
    }
    if (robot_.terrainTooRough(hi - lo, tol_) || std::abs(hi - ref) > robot_.max_step + tol_) {
      return kNo;
    }
    const double z0 = hi + robot_.ground_clearance, z1 = z0 + robot_.body_height;
    const int k0 = grid_.globalIndex(Vec3(0, 0, z0 + 1e-9)).z() - grid_.origin().z();
    const int k1 = grid_.globalIndex(Vec3(0, 0, z1 - 1e-9)).z() - grid_.origin().z();
    for (const auto& [di, dj] : footprint_) {
      for (int k = k0; k <= k1; ++k) {
        if (solid(grid_.atOr(Index3(i + di, j + dj, k), CellState::kFree))) return kNo;
      }
    }
    return hi;
  }

  static constexpr double kNo = std::numeric_limits<double>::quiet_NaN();

 private:
  const DenseGrid& grid_;
  const map::RobotConfig& robot_;
  double res_;
  double tol_;
  std::vector<std::pair<int, int>> footprint_;
};

}  // namespace

FloorAnalysis analyzeFloor(const GroundTruth& truth, const map::RobotConfig& robot) {
  robot.validate();
  const DenseGrid& grid = truth.grid();
  const double res = grid.resolution();
  FloorAnalysis out;
  out.nx = grid.dims().x();
  out.ny = grid.dims().y();
  const std::size_t n = static_cast<std::size_t>(out.nx) * out.ny;
  out.columns.assign(n, FloorAnalysis::Column::kNoFloor);
  out.ground.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.reachable.assign(n, 0);

  const Pose2& s = truth.start();
  std::ostringstream where;
  where << "world.start (" << s.x << ", " << s.y << ")";
  const auto start = grid.localIndex(Vec3(s.x, s.y, truth.startProbeZ()));
  if (!start) {
    const Aabb b = grid.bounds();
    std::ostringstream os;
    os << where.str() << " is outside the world bounds [" << b.min.x() << ", " << b.max.x()
       << "] x [" << b.min.y() << ", " << b.max.y() << "] x [" << b.min.z() << ", " << b.max.z()
       << "]";
    throw ConfigError(os.str());
  }
  // The start's ground: the first solid surface below the probe height in the start column.
  double start_ground = std::numeric_limits<double>::quiet_NaN();
  if (solid(grid.at(*start))) {
    throw ConfigError(where.str() + " is inside an obstacle at the sensor height");
  }
  for (int k = start->z(); k >= 0; --k) {
    if (solid(grid.at(Index3(start->x(), start->y(), k)))) {
      start_ground = grid.cellMin(Index3(start->x(), start->y(), k)).z() + res;
      break;
    }
  }
  if (!std::isfinite(start_ground)) throw ConfigError(where.str() + " has no floor below it");
  out.start_ground_z = start_ground;

  FloorSearch search(grid, robot);
  const double g0 = search.standAt(start->x(), start->y(), start_ground);
  if (!std::isfinite(g0)) {
    throw ConfigError(where.str() +
                      " is not standable: the robot's footprint overlaps an obstacle, a ditch or "
                      "a step edge");
  }

  // Picture classes at the start's level.
  const double z_obst_lo = start_ground + robot.max_step + 0.5 * res;
  const double z_obst_hi = start_ground + robot.sensor_height;
  for (int j = 0; j < out.ny; ++j) {
    for (int i = 0; i < out.nx; ++i) {
      const double g = search.columnGround(i, j, start_ground);
      bool obstacle = std::isinf(g);
      for (int k = grid.globalIndex(Vec3(0, 0, z_obst_lo)).z() - grid.origin().z();
           !obstacle && k <= grid.globalIndex(Vec3(0, 0, z_obst_hi)).z() - grid.origin().z(); ++k) {
        obstacle = solid(grid.atOr(Index3(i, j, k), CellState::kFree));
      }
      out.columns[out.index(i, j)] = obstacle        ? FloorAnalysis::Column::kObstacle
                                     : std::isnan(g) ? FloorAnalysis::Column::kNoFloor
                                                     : FloorAnalysis::Column::kFloor;
    }
  }

  std::deque<std::pair<int, int>> queue;
  out.reachable[out.index(start->x(), start->y())] = 1;
  out.ground[out.index(start->x(), start->y())] = g0;
  queue.emplace_back(start->x(), start->y());
  constexpr int kDi[4] = {-1, 1, 0, 0};
  constexpr int kDj[4] = {0, 0, -1, 1};
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    const double g = out.ground[out.index(i, j)];
    for (int d = 0; d < 4; ++d) {
      const int ni = i + kDi[d], nj = j + kDj[d];
      if (ni < 0 || nj < 0 || ni >= out.nx || nj >= out.ny) continue;
      const std::size_t id = out.index(ni, nj);
      if (out.reachable[id]) continue;
      const double ng = search.standAt(ni, nj, g);
      if (!std::isfinite(ng)) continue;
      out.reachable[id] = 1;
      out.ground[id] = ng;
      queue.emplace_back(ni, nj);
    }
  }
  for (std::uint8_t r : out.reachable) out.reachable_cells += r;
  out.reachable_area_m2 = static_cast<double>(out.reachable_cells) * res * res;
  return out;
}

}  // namespace gg::world
