#include "gg/world/scan_floor.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "gg/common/config_checks.h"
#include "gg/common/error.h"

namespace gg::world {
namespace {

enum class Kind : std::uint8_t { kUnvisited, kFloor, kObstacle, kHole };

constexpr int kDi[4] = {-1, 1, 0, 0};
constexpr int kDj[4] = {0, 0, -1, 1};

// The scan's columns as the model reads them: only occupied cells are returns.
class ColumnReader {
 public:
  ColumnReader(const DenseGrid& grid, double band)
      : grid_(grid), res_(grid.resolution()), band_(band) {}

  bool occupied(int i, int j, int k) const {
    return grid_.atOr(Index3(i, j, k), CellState::kFree) == CellState::kOccupied;
  }
  // Local index of the cell whose top is the height z (z on the grid's cell boundaries).
  int cellBelow(double z) const {
    return static_cast<int>(std::lround(z / res_)) - 1 - grid_.origin().z();
  }
  double top(int k) const { return (grid_.origin().z() + k + 1) * res_; }

  // The column's floor return near `level`: the top of its highest occupied cell with its top
  // from 2 x band below level to band above it; +inf when the cell just above that is occupied
  // (an obstacle), NaN when the range holds no return (a hole). Twice as deep below: beside a low
  // object whose top the growth stood on, the floor is found again, not taken for a hole.
  double floorReturn(int i, int j, double level) const {
    const auto [klo, khi] = range(level);
    if (occupied(i, j, khi + 1)) return std::numeric_limits<double>::infinity();
    for (int k = khi; k >= klo; --k) {
      if (occupied(i, j, k)) return top(k);
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  // Whether the same range of the column holds a never-observed cell: a hole the scan did not
  // see into, not a drop it saw down into.
  bool unobserved(int i, int j, double level) const {
    const auto [klo, khi] = range(level);
    for (int k = khi; k >= klo; --k) {
      if (grid_.atOr(Index3(i, j, k), CellState::kFree) == CellState::kUnknown) return true;
    }
    return false;
  }

 private:
  // The local indices of the lowest and highest cell whose top lies from 2 x band below `level`
  // to band above it.
  std::pair<int, int> range(double level) const {
    const int khi =
        static_cast<int>(std::floor((level + band_) / res_ + 1e-9)) - 1 - grid_.origin().z();
    const int klo =
        static_cast<int>(std::ceil((level - 2.0 * band_) / res_ - 1e-9)) - 1 - grid_.origin().z();
    return {klo, khi};
  }

  const DenseGrid& grid_;
  double res_;
  double band_;
};

// The floor at the start column (i, j): see applyScanFloor. NaN when the column has no return.
double startFloor(const ColumnReader& r, const DenseGrid& grid, int i, int j,
                  std::optional<double> probe_z, double noise) {
  int k0 = -1;
  if (probe_z) {
    // From the cell that holds the probe height down, as analyzeFloor searches the start's ground.
    const int kp = grid.globalIndex(Vec3(0.0, 0.0, *probe_z)).z() - grid.origin().z();
    for (int k = std::min(kp, grid.dims().z() - 1); k >= 0; --k) {
      if (r.occupied(i, j, k)) {
        k0 = k;
        break;
      }
    }
  } else {
    for (int k = 0; k < grid.dims().z() && k0 < 0; ++k) {
      if (r.occupied(i, j, k) && !r.occupied(i, j, k + 1)) k0 = k;
    }
  }
  if (k0 < 0) return std::numeric_limits<double>::quiet_NaN();
  // The highest return within the noise above it, when the next cells up are not solid.
  int best = k0;
  const int steps = static_cast<int>(std::floor(noise / grid.resolution() + 1e-9));
  for (int k = k0 + 1; k <= k0 + steps; ++k) {
    if (r.occupied(i, j, k) && !r.occupied(i, j, k + 1)) best = k;
  }
  return r.top(best);
}

// Sets column (i, j) to a floor whose surface is the cell top `g`: solid from `noise` below, and
// free (no return, no unknown) for `air` above, so rays end on it and nothing stands on it.
void writeFloor(DenseGrid& grid, const ColumnReader& r, int i, int j, double g, double noise,
                double air) {
  const int kg = r.cellBelow(g);
  const int below = std::max(1, static_cast<int>(std::lround(noise / grid.resolution())));
  const int above = std::max(1, static_cast<int>(std::lround(air / grid.resolution())));
  for (int k = kg - below + 1; k <= kg + above; ++k) {
    const Index3 l(i, j, k);
    if (!grid.inBounds(l)) continue;
    grid.set(l, k <= kg ? CellState::kOccupied : CellState::kFree);
  }
}

double median(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

void ScanFloorConfig::validate() const {
  ConfigChecker c("source.floor");
  c.positive("noise_m", noise_m);
  c.positive("window_m", window_m);
  c.nonNegative("max_hole_m", max_hole_m);
  c.positive("band_m", band_m);
  c.require(!(band_m <= noise_m), "band_m must be greater than noise_m");
  c.throwIfAny();
}

const char* toString(ScanFloorConfig::Model m) {
  switch (m) {
    case ScanFloorConfig::Model::kAuto:
      return "auto";
    case ScanFloorConfig::Model::kNone:
      return "none";
    case ScanFloorConfig::Model::kScan:
      return "scan";
  }
  return "invalid";
}

ScanFloorReport applyScanFloor(DenseGrid& grid, const Pose2& start,
                               std::optional<double> start_probe_z, const ScanFloorConfig& config) {
  config.validate();
  const double res = grid.resolution();
  const int nx = grid.dims().x(), ny = grid.dims().y();
  const auto index = [nx](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  const ColumnReader reader(grid, config.band_m);
  std::ostringstream where;
  where << "source.floor (scan model): the start (" << start.x << ", " << start.y << ")";
  const Aabb b = grid.bounds();
  const auto s = grid.localIndex(Vec3(start.x, start.y, b.min.z() + 0.5 * res));
  if (!s) throw ConfigError(where.str() + " is outside the world");

  // The start's floor: the start column, else the nearest column within the window that has one.
  double ref = std::numeric_limits<double>::quiet_NaN();
  const int w = std::max(1, static_cast<int>(std::floor(config.window_m / res + 1e-9)));
  std::vector<std::pair<int, int>> disc;
  for (int dj = -w; dj <= w; ++dj) {
    for (int di = -w; di <= w; ++di) {
      if (di * di + dj * dj <= w * w) disc.emplace_back(di, dj);
    }
  }
  std::vector<std::pair<int, int>> nearest = disc;
  std::stable_sort(nearest.begin(), nearest.end(), [](const auto& a, const auto& c) {
    return a.first * a.first + a.second * a.second < c.first * c.first + c.second * c.second;
  });
  for (const auto& [di, dj] : nearest) {
    const int i = s->x() + di, j = s->y() + dj;
    if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
    ref = startFloor(reader, grid, i, j, start_probe_z, config.noise_m);
    if (std::isfinite(ref)) break;
  }
  if (!std::isfinite(ref)) {
    throw ConfigError(where.str() + " has no floor return within source.floor.window_m = " +
                      std::to_string(config.window_m) + " m");
  }

  // Growth over the columns from the start. The growth spreads over all the floor it can reach
  // before it crosses a hole (a floor column goes to the front of the queue, a hole to the back),
  // so that a column next to floor is reached, and its floor searched, from that floor, not at
  // a height carried across a long unobserved stretch. Within the floor the order is last in,
  // first out; it is fixed, so the result is deterministic.
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  std::vector<Kind> kind(n, Kind::kUnvisited);
  std::vector<double> level(n, 0.0), top(n, std::numeric_limits<double>::quiet_NaN());
  std::deque<std::pair<int, int>> queue;
  const auto visit = [&](int i, int j, double from_level) {
    const std::size_t id = index(i, j);
    const double f = reader.floorReturn(i, j, from_level);
    level[id] = from_level;
    if (std::isnan(f)) {
      kind[id] = Kind::kHole;
      queue.emplace_back(i, j);
    } else if (std::isinf(f)) {
      kind[id] = Kind::kObstacle;
    } else {
      kind[id] = Kind::kFloor;
      top[id] = f;
      level[id] = f;
      queue.emplace_front(i, j);
    }
  };
  visit(s->x(), s->y(), ref);
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    for (int d = 0; d < 4; ++d) {
      const int ni = i + kDi[d], nj = j + kDj[d];
      if (ni < 0 || nj < 0 || ni >= nx || nj >= ny || kind[index(ni, nj)] != Kind::kUnvisited) {
        continue;
      }
      visit(ni, nj, level[index(i, j)]);
    }
  }

  ScanFloorReport report;
  report.reference_z = ref;
  report.hole_left.assign(n, 0);
  // Noise: the local floor is the median return of the window (computed on the scan as read,
  // before any column is rewritten).
  std::vector<double> local(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> samples;
  samples.reserve(disc.size());
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (kind[index(i, j)] != Kind::kFloor) continue;
      samples.clear();
      for (const auto& [di, dj] : disc) {
        const int qi = i + di, qj = j + dj;
        if (qi < 0 || qj < 0 || qi >= nx || qj >= ny) continue;
        if (kind[index(qi, qj)] == Kind::kFloor) samples.push_back(top[index(qi, qj)]);
      }
      local[index(i, j)] = median(samples);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::size_t id = index(i, j);
      if (kind[id] != Kind::kFloor) continue;
      ++report.floor_columns;
      if (std::abs(top[id] - local[id]) > config.noise_m + 1e-9) {
        ++report.kept_columns;
        continue;
      }
      writeFloor(grid, reader, i, j, local[id], config.noise_m, config.noise_m);
      ++report.smoothed_columns;
    }
  }

  // Holes: a column without a return is floor when, looking along the 8 axis and diagonal
  // directions, every one meets floor or an obstacle within max_hole_m and at least half meet
  // floor; it gets the median floor they meet. A drop or opening wider than max_hole_m in any
  // direction stays open; so does the edge of one.
  constexpr int kDirI[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  constexpr int kDirJ[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  std::vector<std::pair<std::size_t, double>> fills;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (kind[index(i, j)] != Kind::kHole) continue;
      samples.clear();
      bool closed = true;
      for (int d = 0; d < 8 && closed; ++d) {
        const double step = res * std::hypot(kDirI[d], kDirJ[d]);
        const int steps = static_cast<int>(std::floor(config.max_hole_m / step + 1e-9));
        bool met = false;
        for (int t = 1; t <= steps && !met; ++t) {
          const int qi = i + t * kDirI[d], qj = j + t * kDirJ[d];
          if (qi < 0 || qj < 0 || qi >= nx || qj >= ny) break;
          const Kind q = kind[index(qi, qj)];
          if (q == Kind::kFloor) samples.push_back(local[index(qi, qj)]);
          met = q == Kind::kFloor || q == Kind::kObstacle;
        }
        closed = met;
      }
      // A column reached at another height than its own floor (beside a low object whose top
      // the growth stood on) has a return near the floor around it: not a hole there.
      const double g = closed && samples.size() >= 4 ? median(samples) : 0.0;
      if (closed && samples.size() >= 4 && std::isnan(reader.floorReturn(i, j, g))) {
        fills.emplace_back(index(i, j), g);
      } else if (closed && samples.size() >= 4) {
        continue;
      } else if (reader.unobserved(i, j, level[index(i, j)])) {
        report.hole_left[index(i, j)] = 1;
        ++report.hole_columns_left;
      } else {
        ++report.drop_columns;
      }
    }
  }
  // Written after the search, so that a filled column does not close its neighbour's view. A
  // filled hole's air is free up to the band: the scan saw neither its floor nor, often, the
  // cells just above it, and a ray must reach the floor it now has.
  for (const auto& [id, g] : fills) {
    writeFloor(grid, reader, static_cast<int>(id % nx), static_cast<int>(id / nx), g,
               config.noise_m, config.band_m);
  }
  report.hole_columns_filled = fills.size();
  return report;
}

}  // namespace gg::world
