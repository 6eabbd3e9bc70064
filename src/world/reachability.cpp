#include "gg/world/reachability.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <sstream>
#include <string>

#include "floor_search.h"

#include "gg/common/error.h"

namespace gg::world {
namespace {

// A height for messages, in metres with centimetres.
std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::int32_t FloorAnalysis::cellAt(int i, int j, double g, double tolerance) const {
  if (i < 0 || j < 0 || i >= nx || j >= ny || column_first.empty()) return -1;
  std::int32_t best = -1;
  double best_dz = tolerance;
  for (std::int32_t c = column_first[index(i, j)]; c >= 0; c = next_in_column[c]) {
    const double dz = std::abs(cells[c].ground - g);
    if (dz <= best_dz) {
      best_dz = dz;
      best = c;
    }
  }
  return best;
}

std::int32_t FloorAnalysis::storeyCell(std::size_t column, int storey) const {
  if (column_first.empty()) return -1;
  for (std::int32_t c = column_first[column]; c >= 0; c = next_in_column[c]) {
    if (cells[c].storey == storey) return c;
  }
  return -1;
}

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
  detail::FloorSearch search(grid, robot, truth.unknownCells());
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
    Refusal why;
    g0 = search.standAt(si, sj, start_ground, &why);
    if (!std::isfinite(g0)) {
      throw ConfigError(where.str() + " is not standable on the surface at z = " +
                        metres(start_ground) + ": " + why.text);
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
      Refusal why;
      g0 = search.standAt(si, sj, surface, &why);
      if (std::isfinite(g0)) {
        start_ground = surface;
      } else if (first_why.empty()) {
        first_why = why.text;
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

  // The fill over floor cells: a column's cells are at least the body's top apart (two floors the
  // robot stands on), so a reached ground within that of a cell is that cell.
  out.layer_gap = robot.ground_clearance + robot.body_height;
  const double step_reach = robot.max_step + 0.5 * res;
  out.column_first.assign(n, -1);
  std::vector<std::array<std::int32_t, 4>> links;
  const auto addCell = [&](int i, int j, double g) {
    const auto c = static_cast<std::int32_t>(out.cells.size());
    out.cells.push_back({i, j, g, 0});
    links.push_back({-1, -1, -1, -1});
    // Appended at the column's tail, so a column lists its cells in the fill's order.
    out.next_in_column.push_back(-1);
    std::int32_t* tail = &out.column_first[out.index(i, j)];
    while (*tail >= 0) tail = &out.next_in_column[*tail];
    *tail = c;
    const std::size_t id = out.index(i, j);
    if (!out.reachable[id]) {
      out.reachable[id] = 1;
      out.ground[id] = g;
    }
    return c;
  };
  std::deque<std::int32_t> queue;
  queue.push_back(addCell(si, sj, g0));
  constexpr int kDi[4] = {-1, 1, 0, 0};
  constexpr int kDj[4] = {0, 0, -1, 1};
  while (!queue.empty()) {
    const std::int32_t c = queue.front();
    queue.pop_front();
    const FloorCell cell = out.cells[c];
    for (int d = 0; d < 4; ++d) {
      if (links[c][d] >= 0) continue;
      const int ni = cell.i + kDi[d], nj = cell.j + kDj[d];
      if (ni < 0 || nj < 0 || ni >= out.nx || nj >= out.ny) continue;
      // A neighbour already reached on this surface (within a step) is joined without a search:
      // the fill's hot path asks the ground truth only about floor it has not reached.
      std::int32_t nc = out.cellAt(ni, nj, cell.ground, step_reach);
      if (nc < 0) {
        const double ng = search.standAt(ni, nj, cell.ground);
        if (!std::isfinite(ng)) continue;
        nc = out.cellAt(ni, nj, ng, out.layer_gap);
        if (nc < 0) {
          nc = addCell(ni, nj, ng);
          queue.push_back(nc);
        }
      }
      links[c][d] = nc;
      // The opposite direction: -x <-> +x, -y <-> +y.
      std::int32_t& back = links[nc][d ^ 1];
      if (back < 0) back = c;
    }
  }
  labelStoreys(out, links, res);
  // Picture classes: at each reachable column's own ground (a sloped field or a ramp), elsewhere
  // at the start's level; per storey (a world of several) at the column's cell of that storey,
  // elsewhere at the storey's mean ground.
  const auto pictureClass = [&](int i, int j, double level) {
    const double g = search.columnGround(i, j, level);
    bool obstacle = g == std::numeric_limits<double>::infinity();
    const double z_lo = level + robot.max_step + 0.5 * res;
    const double z_hi = level + robot.sensor_height;
    for (int k = grid.globalIndex(Vec3(0, 0, z_lo)).z() - grid.origin().z();
         !obstacle && k <= grid.globalIndex(Vec3(0, 0, z_hi)).z() - grid.origin().z(); ++k) {
      obstacle = search.solid(grid.atOr(Index3(i, j, k), CellState::kFree));
    }
    return obstacle        ? FloorAnalysis::Column::kObstacle
           : std::isnan(g) ? FloorAnalysis::Column::kNoFloor
                           : FloorAnalysis::Column::kFloor;
  };
  if (out.storeys.size() > 1) out.storey_columns.assign(out.storeys.size(), out.columns);
  for (int j = 0; j < out.ny; ++j) {
    for (int i = 0; i < out.nx; ++i) {
      const std::size_t id = out.index(i, j);
      out.columns[id] = pictureClass(i, j, out.reachable[id] ? out.ground[id] : start_ground);
      for (std::size_t k = 0; k < out.storey_columns.size(); ++k) {
        const std::int32_t c = out.storeyCell(id, static_cast<int>(k));
        out.storey_columns[k][id] =
            pictureClass(i, j, c >= 0 ? out.cells[c].ground : out.storeys[k].mean_ground);
      }
    }
  }
  out.reachable_cells = out.cells.size();
  out.reachable_area_m2 = static_cast<double>(out.reachable_cells) * res * res;
  return out;
}

}  // namespace gg::world
