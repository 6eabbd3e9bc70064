#ifndef GG_WORLD_FLOOR_SEARCH_H_
#define GG_WORLD_FLOOR_SEARCH_H_

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gg/common/cell_state.h"
#include "gg/map/robot_config.h"
#include "gg/world/dense_grid.h"
#include "gg/world/ground_truth.h"
#include "gg/world/refusal.h"

namespace gg::world::detail {

// The ground truth's standability rules, shared by the floor analysis's flood fill (the robot's
// centre quantised to a column) and BodyCheck (the robot at its exact position).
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
  double standAt(int i, int j, double ref, Refusal* why = nullptr) const {
    return standOn(i, j, footprint_, footprint_, needed_, ref, why);
  }

  // The robot with its centre exactly at (x, y), not at its column's centre: the ground is
  // sampled at the columns whose centres lie within the footprint radius of (x, y), and the body
  // meets every column whose square the footprint disc overlaps (touching is no overlap). NaN
  // when it cannot stand there; outside the grid it never can.
  double standAtPoint(double x, double y, double ref, Refusal* why = nullptr) const {
    const double zmid = grid_.bounds().min.z() + 0.5 * res_;
    const auto base = grid_.localIndex(Vec3(x, y, zmid));
    if (!base) {
      if (why != nullptr) *why = {RefusalKind::kOutsideWorld, "outside the world"};
      return kNo;
    }
    const double r = robot_.footprintRadius();
    const int reach = static_cast<int>(std::ceil(r / res_)) + 1;
    point_ground_.clear();
    point_body_.clear();
    for (int dj = -reach; dj <= reach; ++dj) {
      for (int di = -reach; di <= reach; ++di) {
        const Index3 l(base->x() + di, base->y() + dj, 0);
        const Vec3 lo = grid_.cellMin(l);
        const double cx = lo.x() + 0.5 * res_ - x, cy = lo.y() + 0.5 * res_ - y;
        if (cx * cx + cy * cy <= r * r + 1e-9) point_ground_.emplace_back(di, dj);
        const double ex = std::max({lo.x() - x, 0.0, x - (lo.x() + res_)});
        const double ey = std::max({lo.y() - y, 0.0, y - (lo.y() + res_)});
        if (ex * ex + ey * ey < r * r - 1e-9) point_body_.emplace_back(di, dj);
      }
    }
    const std::size_t needed = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil(robot_.min_floor_support * point_ground_.size())));
    return standOn(base->x(), base->y(), point_ground_, point_body_, needed, ref, why);
  }

 private:
  using Offsets = std::vector<std::pair<int, int>>;

  // Ground of the robot at column (i, j) with its ground searched near ref, the ground sampled
  // at the columns `ground` and the body checked over the columns `body` (offsets from (i, j)).
  double standOn(int i, int j, const Offsets& ground, const Offsets& body, std::size_t needed,
                 double ref, Refusal* why) const {
    char buf[200];
    const auto fail = [&](RefusalKind kind, const char* text) {
      if (why != nullptr) *why = {kind, text};
      return kNo;
    };
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::size_t grounded = 0;
    for (const auto& [di, dj] : ground) {
      const int fi = i + di, fj = j + dj;
      if (fi < 0 || fj < 0 || fi >= grid_.dims().x() || fj >= grid_.dims().y()) {
        return fail(RefusalKind::kOutsideWorld, "the footprint reaches beyond the world's edge");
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
        return fail(std::isnan(g) ? RefusalKind::kDrop : RefusalKind::kStepOrWall, buf);
      }
      lo = std::min(lo, g);
      hi = std::max(hi, g);
      ++grounded;
    }
    // As the classifier's assume_level rule: enough of the footprint must have observed ground.
    if (grounded < needed) {
      if (why == nullptr) return kNo;
      std::snprintf(buf, sizeof buf,
                    "unobserved floor: only %zu of %zu footprint columns have observed ground "
                    "(need %zu)",
                    grounded, ground.size(), needed);
      return fail(RefusalKind::kUnobservedFloor, buf);
    }
    if (robot_.terrainTooRough(hi - lo, tol_)) {
      if (why == nullptr) return kNo;
      const double slope = robot_.slopeDeg(hi - lo, tol_);
      std::snprintf(buf, sizeof buf,
                    "untraversable: the ground under the footprint spans a step of %.2f m, a "
                    "slope of %.1f deg (limits %.2f m, %.1f deg)",
                    hi - lo, slope, robot_.max_step, robot_.max_slope_deg);
      return fail(RefusalKind::kRoughTerrain, buf);
    }
    if (std::abs(hi - ref) > robot_.max_step + tol_) {
      if (why == nullptr) return kNo;
      std::snprintf(buf, sizeof buf, "untraversable: a step of %.2f m (limit %.2f m)", hi - ref,
                    robot_.max_step);
      return fail(RefusalKind::kStep, buf);
    }
    const double z0 = hi + robot_.ground_clearance, z1 = z0 + robot_.body_height;
    const int k0 = grid_.globalIndex(Vec3(0, 0, z0 + 1e-9)).z() - grid_.origin().z();
    const int k1 = grid_.globalIndex(Vec3(0, 0, z1 - 1e-9)).z() - grid_.origin().z();
    for (const auto& [di, dj] : body) {
      for (int k = k0; k <= k1; ++k) {
        const Index3 l(i + di, j + dj, k);
        if (solid(grid_.atOr(l, CellState::kFree))) {
          if (why == nullptr) return kNo;
          const Vec3 c = grid_.cellCenter(l);
          std::snprintf(buf, sizeof buf,
                        "body collision: the body overlaps a %s cell at (%.2f, %.2f, %.2f)",
                        grid_.at(l) == CellState::kUnknown ? "never-observed (opaque)" : "solid",
                        c.x(), c.y(), c.z());
          return fail(RefusalKind::kBodyCollision, buf);
        }
      }
    }
    return hi;
  }

  static constexpr double kNo = std::numeric_limits<double>::quiet_NaN();

  const DenseGrid& grid_;
  const map::RobotConfig& robot_;
  double res_;
  double tol_;
  bool unknown_solid_;
  Offsets footprint_;
  mutable Offsets point_ground_;  // standAtPoint's scratch, so a step allocates nothing
  mutable Offsets point_body_;
  std::size_t needed_ = 1;  // footprint columns that must have observed ground
};

}  // namespace gg::world::detail

#endif  // GG_WORLD_FLOOR_SEARCH_H_
