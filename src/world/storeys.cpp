#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <numeric>
#include <vector>

#include "gg/world/reachability.h"

namespace gg::world {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The cell `steps` links from c in direction d (or as far as the surface goes), and how far.
std::pair<std::int32_t, int> walk(const std::vector<std::array<std::int32_t, 4>>& links,
                                  std::int32_t c, int d, int steps) {
  int n = 0;
  while (n < steps && links[c][d] >= 0) {
    c = links[c][d];
    ++n;
  }
  return {c, n};
}

// Whether any other cell of c's column carries `label` in `labels`.
bool columnHas(const FloorAnalysis& f, const std::vector<std::int32_t>& labels, std::int32_t c,
               std::int32_t label) {
  const FloorCell& cell = f.cells[c];
  for (std::int32_t o = f.column_first[f.index(cell.i, cell.j)]; o >= 0; o = f.next_in_column[o]) {
    if (o != c && labels[o] == label) return true;
  }
  return false;
}

}  // namespace

void labelStoreys(FloorAnalysis& f, const std::vector<std::array<std::int32_t, 4>>& links,
                  double resolution) {
  const auto n = static_cast<std::int32_t>(f.cells.size());
  f.storeys.clear();
  f.start_storey = 0;
  if (n == 0) return;

  // Level cells: the surface's slope over the baseline each way, per axis. An axis along which
  // the surface spans less than the baseline (a narrow corridor across it) measures no slope.
  const int base = std::max(1, static_cast<int>(std::lround(kStoreySlopeBaseM / resolution)));
  const double max_tan = std::tan(kStoreyMaxSlopeDeg * kPi / 180.0);
  std::vector<std::uint8_t> level(n, 1);
  for (std::int32_t c = 0; c < n; ++c) {
    double g2 = 0.0;
    for (int axis = 0; axis < 2; ++axis) {
      const auto [lo, nlo] = walk(links, c, 2 * axis, base);
      const auto [hi, nhi] = walk(links, c, 2 * axis + 1, base);
      if (nlo + nhi < base) continue;
      const double g = (f.cells[hi].ground - f.cells[lo].ground) / ((nlo + nhi) * resolution);
      g2 += g * g;
    }
    level[c] = g2 <= max_tan * max_tan;
  }

  // Regions: connected level cells that never share a column (a gently sloped helix is cut where
  // it comes round over itself), and every other cell alone. Labelled in the fill's order.
  std::vector<std::int32_t> region(n, -1);
  std::vector<std::int32_t> region_size;  // per region, in the order of their first cells
  std::deque<std::int32_t> queue;
  for (std::int32_t s = 0; s < n; ++s) {
    if (region[s] >= 0) continue;
    const auto r = static_cast<std::int32_t>(region_size.size());
    region_size.push_back(1);
    region[s] = r;
    if (!level[s]) continue;
    queue.assign(1, s);
    while (!queue.empty()) {
      const std::int32_t c = queue.front();
      queue.pop_front();
      for (int d = 0; d < 4; ++d) {
        const std::int32_t o = links[c][d];
        if (o < 0 || region[o] >= 0 || !level[o] || columnHas(f, region, o, r)) continue;
        region[o] = r;
        ++region_size[r];
        queue.push_back(o);
      }
    }
  }
  const auto regions = static_cast<std::int32_t>(region_size.size());
  // The cells of each region, and each region's neighbouring regions, in the fill's order.
  std::vector<std::vector<std::int32_t>> members(regions), neighbours(regions);
  for (std::int32_t c = 0; c < n; ++c) {
    members[region[c]].push_back(c);
    for (int d = 0; d < 4; ++d) {
      const std::int32_t o = links[c][d];
      if (o >= 0 && region[o] != region[c]) neighbours[region[c]].push_back(region[o]);
    }
  }

  // Storeys: the largest unassigned region seeds one, which absorbs neighbouring regions breadth
  // first while none of their cells shares a column with one of its own.
  std::vector<std::int32_t> order(regions);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return region_size[a] > region_size[b]; });
  std::vector<std::int32_t> storey(n, -1);
  std::vector<std::int32_t> region_storey(regions, -1);
  std::int32_t storeys = 0;
  std::deque<std::int32_t> pending;
  for (const std::int32_t seed : order) {
    if (region_storey[seed] >= 0) continue;
    const std::int32_t s = storeys++;
    pending.assign(1, seed);
    region_storey[seed] = s;
    for (const std::int32_t c : members[seed]) storey[c] = s;
    while (!pending.empty()) {
      const std::int32_t r = pending.front();
      pending.pop_front();
      for (const std::int32_t o : neighbours[r]) {
        if (region_storey[o] >= 0) continue;
        const bool stacked = std::any_of(members[o].begin(), members[o].end(), [&](std::int32_t c) {
          return columnHas(f, storey, c, s);
        });
        if (stacked) continue;
        region_storey[o] = s;
        for (const std::int32_t c : members[o]) storey[c] = s;
        pending.push_back(o);
      }
    }
  }

  // Numbered by ascending mean ground (ties: the order they were found in).
  std::vector<double> sum(storeys, 0.0);
  std::vector<std::size_t> count(storeys, 0);
  for (std::int32_t c = 0; c < n; ++c) {
    sum[storey[c]] += f.cells[c].ground;
    ++count[storey[c]];
  }
  std::vector<std::int32_t> by_height(storeys);
  std::iota(by_height.begin(), by_height.end(), 0);
  std::stable_sort(by_height.begin(), by_height.end(), [&](std::int32_t a, std::int32_t b) {
    return sum[a] / count[a] < sum[b] / count[b];
  });
  std::vector<int> rank(storeys);
  for (std::int32_t k = 0; k < storeys; ++k) rank[by_height[k]] = k;
  f.storeys.assign(storeys, Storey());
  for (std::int32_t c = 0; c < n; ++c) {
    FloorCell& cell = f.cells[c];
    cell.storey = rank[storey[c]];
    Storey& s = f.storeys[cell.storey];
    if (s.cells == 0) {
      s.min_ground = s.max_ground = cell.ground;
    } else {
      s.min_ground = std::min(s.min_ground, cell.ground);
      s.max_ground = std::max(s.max_ground, cell.ground);
    }
    ++s.cells;
    s.mean_ground += cell.ground;
  }
  for (Storey& s : f.storeys) {
    s.mean_ground /= static_cast<double>(s.cells);
    s.area_m2 = static_cast<double>(s.cells) * resolution * resolution;
  }
  f.start_storey = f.cells[0].storey;
}

int storeyUnder(const GroundTruth& truth, const FloorAnalysis& floor, const Vec3& sensor,
                double sensor_height) {
  const auto l = truth.grid().localIndex(Vec3(sensor.x(), sensor.y(), truth.bounds().min.z()));
  if (!l) return -1;
  const std::int32_t c = floor.cellAt(l->x(), l->y(), sensor.z() - sensor_height, floor.layer_gap);
  return c < 0 ? -1 : floor.cells[c].storey;
}

}  // namespace gg::world
