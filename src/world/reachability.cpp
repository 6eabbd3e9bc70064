#include "gg/world/reachability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <sstream>
#include <string>

#include "gg/common/error.h"

namespace gg::world {
namespace {

class FloorSearch {
 public:
  FloorSearch(const DenseGrid& grid, const map::RobotConfig& robot, UnknownCells unknown)
      : grid_(grid),
        robot_(robot),
        res_(grid.resolution()),
        tol_(0.5 * grid.resolution()),
        unknown_solid_(unknown != UnknownCells::kUnobserved) {
    const int reach = static_cast<int>(std::floor(robot.footprintRadius() / res_ + 1e-9));
    const double r2 = robot.footprintRadius() * robot.footprintRadius() + 1e-9;
    for (int dj = -reach; dj <= reach; ++dj) {
      for (int di = -reach; di <= reach; ++di) {
        if ((di * di + dj * dj) * res_ * res_ <= r2) footprint_.emplace_back(di, dj);
      }
    }
    needed_ = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil(robot.min_floor_support * footprint_.size())));
  }

  // Whether a cell is an obstacle or ground: occupied always, never-observed unless the policy
  // is UnknownCells::kUnobserved (then only the map's own observed cells decide).
  bool solid(CellState s) const {
    return s == CellState::kOccupied || (s == CellState::kUnknown && unknown_solid_);
  }

  // Ground under column (i, j) within +-(max_step + tol) of ref: the top of the first solid cell
  // going down. NaN when the column is free throughout (a drop), +inf when it is solid at the top,
  // -inf when no solid cell is found but never-observed cells are (an unobserved floor column).
  double columnGround(int i, int j, double ref) const {
    const double reach = robot_.max_step + tol_;
    const int ktop = grid_.globalIndex(Vec3(0, 0, ref + reach)).z() - grid_.origin().z();
    const int kbot = grid_.globalIndex(Vec3(0, 0, ref - reach)).z() - grid_.origin().z();
    bool unobserved = false;
    for (int k = ktop; k >= kbot; --k) {
      const CellState c = grid_.atOr(Index3(i, j, k), CellState::kFree);
      if (solid(c)) {
        if (k == ktop) return std::numeric_limits<double>::infinity();
        return grid_.cellMin(Index3(i, j, k)).z() + res_;
      }
      unobserved = unobserved || c == CellState::kUnknown;
    }
    return unobserved ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::quiet_NaN();
  }

  // Ground of the robot standing at column (i, j) with its ground searched near ref, or NaN when
  // it cannot stand there; `why` (when given) receives the reason, so the flood fill's hot path
  // formats nothing.
  double standAt(int i, int j, double ref, std::string* why = nullptr) const {
    char buf[200];
    const auto fail = [&](const char* text) {
      if (why != nullptr) *why = text;
      return kNo;
    };
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::size_t grounded = 0;
    for (const auto& [di, dj] : footprint_) {
      const int fi = i + di, fj = j + dj;
      if (fi < 0 || fj < 0 || fi >= grid_.dims().x() || fj >= grid_.dims().y()) {
        return fail("the footprint reaches beyond the world's edge");
      }
      const double g = columnGround(fi, fj, ref);
      if (g == -std::numeric_limits<double>::infinity()) continue;  // unobserved: assumed level
      if (!std::isfinite(g)) {
        if (why == nullptr) return kNo;
        const Vec3 c = grid_.cellCenter(Index3(fi, fj, 0));
        std::snprintf(buf, sizeof buf,
                      std::isnan(g) ? "untraversable: drop, no floor within %.2f m of z = %.2f "
                                      "under the footprint at (%.2f, %.2f)"
                                    : "untraversable: a step or wall higher than %.2f m above "
                                      "z = %.2f under the footprint at (%.2f, %.2f)",
                      robot_.max_step + tol_, ref, c.x(), c.y());
        return fail(buf);
      }
      lo = std::min(lo, g);
      hi = std::max(hi, g);
      ++grounded;
    }
    // As the classifier's assume_level rule: enough of the footprint must have observed ground.
    if (grounded < needed_) {
      if (why == nullptr) return kNo;
      std::snprintf(buf, sizeof buf,
                    "unobserved floor: only %zu of %zu footprint columns have observed ground "
                    "(need %zu)",
                    grounded, footprint_.size(), needed_);
      return fail(buf);
    }
    if (robot_.terrainTooRough(hi - lo, tol_)) {
      if (why == nullptr) return kNo;
      const double slope = robot_.slopeDeg(hi - lo, tol_);
      std::snprintf(buf, sizeof buf,
                    "untraversable: the ground under the footprint spans a step of %.2f m, a "
                    "slope of %.1f deg (limits %.2f m, %.1f deg)",
                    hi - lo, slope, robot_.max_step, robot_.max_slope_deg);
      return fail(buf);
    }
    if (std::abs(hi - ref) > robot_.max_step + tol_) {
      if (why == nullptr) return kNo;
      std::snprintf(buf, sizeof buf, "untraversable: a step of %.2f m (limit %.2f m)", hi - ref,
                    robot_.max_step);
      return fail(buf);
    }
    const double z0 = hi + robot_.ground_clearance, z1 = z0 + robot_.body_height;
    const int k0 = grid_.globalIndex(Vec3(0, 0, z0 + 1e-9)).z() - grid_.origin().z();
    const int k1 = grid_.globalIndex(Vec3(0, 0, z1 - 1e-9)).z() - grid_.origin().z();
    for (const auto& [di, dj] : footprint_) {
      for (int k = k0; k <= k1; ++k) {
        const Index3 l(i + di, j + dj, k);
        if (solid(grid_.atOr(l, CellState::kFree))) {
          if (why == nullptr) return kNo;
          const Vec3 c = grid_.cellCenter(l);
          std::snprintf(buf, sizeof buf,
                        "body collision: the body overlaps a %s cell at (%.2f, %.2f, %.2f)",
                        grid_.at(l) == CellState::kUnknown ? "never-observed (opaque)" : "solid",
                        c.x(), c.y(), c.z());
          return fail(buf);
        }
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
  bool unknown_solid_;
  std::vector<std::pair<int, int>> footprint_;
  std::size_t needed_ = 1;  // footprint columns that must have observed ground
};

// A height for messages, in metres with centimetres.
std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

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
  const Aabb b = grid.bounds();
  const auto column = grid.localIndex(Vec3(s.x, s.y, 0.5 * (b.min.z() + b.max.z())));
  if (!column) {
    std::ostringstream os;
    os << where.str() << " is outside the world bounds [" << b.min.x() << ", " << b.max.x()
       << "] x [" << b.min.y() << ", " << b.max.y() << "]";
    throw ConfigError(os.str());
  }
  const int si = column->x(), sj = column->y();
  FloorSearch search(grid, robot, truth.unknownCells());
  // The start's ground. With a probe height: the first surface below it (a chosen storey).
  // Without one (real maps carry no start height): the lowest standable surface of the column.
  double start_ground = std::numeric_limits<double>::quiet_NaN();
  double g0 = start_ground;
  if (const std::optional<double>& probe = truth.startProbeZ()) {
    const auto start = grid.localIndex(Vec3(s.x, s.y, *probe));
    if (!start) {
      std::ostringstream os;
      os << where.str() << ": the probe height z = " << *probe
         << " is outside the world's z bounds [" << b.min.z() << ", " << b.max.z()
         << "]; pass --probe-z with a height between the start's floor and anything above it";
      throw ConfigError(os.str());
    }
    if (search.solid(grid.at(*start))) {
      throw ConfigError(where.str() +
                        " is inside an obstacle at the probe height z = " + metres(*probe));
    }
    for (int k = start->z(); k >= 0; --k) {
      if (search.solid(grid.at(Index3(si, sj, k)))) {
        start_ground = grid.cellMin(Index3(si, sj, k)).z() + res;
        break;
      }
    }
    if (!std::isfinite(start_ground)) {
      throw ConfigError(where.str() + " has no floor below the probe height z = " + metres(*probe));
    }
    out.start_ground_source = "the first surface below the probe height z = " + metres(*probe);
    std::string why;
    g0 = search.standAt(si, sj, start_ground, &why);
    if (!std::isfinite(g0)) {
      throw ConfigError(where.str() + " is not standable on the surface at z = " +
                        metres(start_ground) + ": " + why);
    }
  } else {
    std::string first_why;
    double first_surface = std::numeric_limits<double>::quiet_NaN();
    int surfaces = 0;
    for (int k = 0; k < grid.dims().z() && !std::isfinite(g0); ++k) {
      const bool here = search.solid(grid.at(Index3(si, sj, k)));
      const bool above = k + 1 < grid.dims().z() && search.solid(grid.at(Index3(si, sj, k + 1)));
      if (!here || above) continue;
      const double surface = grid.cellMin(Index3(si, sj, k)).z() + res;
      // The top of the grid is the outside of the data (an octree's opaque unobserved mass has
      // its spare free border there), not a floor: the body must fit below the grid's top cell.
      if (surface + robot.ground_clearance + robot.body_height > b.max.z() - res) break;
      ++surfaces;
      std::string why;
      g0 = search.standAt(si, sj, surface, &why);
      if (std::isfinite(g0)) {
        start_ground = surface;
      } else if (first_why.empty()) {
        first_why = why;
        first_surface = surface;
      }
    }
    if (surfaces == 0)
      throw ConfigError(where.str() + " has no floor: the column holds no surface");
    if (!std::isfinite(g0)) {
      throw ConfigError(where.str() + " has no standable surface in its column (" +
                        std::to_string(surfaces) + " surfaces); the lowest, at z = " +
                        metres(first_surface) + ", is not standable: " + first_why);
    }
    out.start_ground_source = "the lowest standable of " + std::to_string(surfaces) +
                              " surface(s) in the start column; --probe-z picks another storey";
  }
  out.start_ground_z = start_ground;

  // Picture classes at the start's level.
  const double z_obst_lo = start_ground + robot.max_step + 0.5 * res;
  const double z_obst_hi = start_ground + robot.sensor_height;
  for (int j = 0; j < out.ny; ++j) {
    for (int i = 0; i < out.nx; ++i) {
      const double g = search.columnGround(i, j, start_ground);
      bool obstacle = g == std::numeric_limits<double>::infinity();
      for (int k = grid.globalIndex(Vec3(0, 0, z_obst_lo)).z() - grid.origin().z();
           !obstacle && k <= grid.globalIndex(Vec3(0, 0, z_obst_hi)).z() - grid.origin().z(); ++k) {
        obstacle = search.solid(grid.atOr(Index3(i, j, k), CellState::kFree));
      }
      out.columns[out.index(i, j)] = obstacle        ? FloorAnalysis::Column::kObstacle
                                     : std::isnan(g) ? FloorAnalysis::Column::kNoFloor
                                                     : FloorAnalysis::Column::kFloor;
    }
  }

  std::deque<std::pair<int, int>> queue;
  out.reachable[out.index(si, sj)] = 1;
  out.ground[out.index(si, sj)] = g0;
  queue.emplace_back(si, sj);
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
