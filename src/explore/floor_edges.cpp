#include "gg/explore/floor_edges.h"

#include <algorithm>
#include <cmath>

#include <octomap/OcTree.h>

namespace gg::explore {
namespace {

// The bands of a floor edge in voxels: the ground search's (step limit plus half a voxel, at
// least one voxel) and the body's top above the ground.
struct Bands {
  int step;
  int body;
};

Bands bandsOf(const FloorEdgeShape& shape, double res) {
  const int step = std::max(1, static_cast<int>(std::floor((shape.max_step + 0.5 * res) / res)));
  const int body = std::max(step + 1, static_cast<int>(std::ceil(shape.body_top / res)));
  return {step, body};
}

using Key = octomap::OcTreeKey;

CellState at(const map::OccupancyMap& map, int kx, int ky, int kz) {
  if (kx < 0 || ky < 0 || kz < 0 || kx > 0xFFFF || ky > 0xFFFF || kz > 0xFFFF) {
    return CellState::kUnknown;
  }
  return map.cellState(Key(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                           static_cast<octomap::key_type>(kz)));
}

// Voxel kz of the column is observed floor with room for the body above it.
bool observedGround(const map::OccupancyMap& map, int kx, int ky, int kz, const Bands& b) {
  if (at(map, kx, ky, kz) != CellState::kOccupied) return false;
  if (at(map, kx, ky, kz + 1) != CellState::kFree) return false;
  for (int dz = 2; dz <= b.body; ++dz) {
    if (at(map, kx, ky, kz + dz) == CellState::kOccupied) return false;
  }
  return true;
}

// The column holds no observed floor near ground voxel kz, some unknown voxel there, and no
// obstacle in the body's heights above.
bool unobservedFloor(const map::OccupancyMap& map, int kx, int ky, int kz, const Bands& b) {
  bool unknown = false;
  for (int dz = -b.step; dz <= b.body; ++dz) {
    const CellState s = at(map, kx, ky, kz + dz);
    if (s == CellState::kOccupied) return false;
    unknown = unknown || (dz <= b.step && s == CellState::kUnknown);
  }
  return unknown;
}

bool edgeAt(const map::OccupancyMap& map, int kx, int ky, int kz, const Bands& b) {
  if (!observedGround(map, kx, ky, kz, b)) return false;
  return unobservedFloor(map, kx + 1, ky, kz, b) || unobservedFloor(map, kx - 1, ky, kz, b) ||
         unobservedFloor(map, kx, ky + 1, kz, b) || unobservedFloor(map, kx, ky - 1, kz, b);
}

}  // namespace

bool isFloorEdge(const map::OccupancyMap& map, const Vec3& sensor, const FloorEdgeShape& shape) {
  if (!map.addressable(sensor)) return false;
  const octomap::OcTree& tree = *map.octree();
  const double res = map.resolution();
  const Vec3 l = map.toLocal(sensor);
  const double ground = l.z() - shape.sensor_height;
  return edgeAt(map, tree.coordToKey(l.x()), tree.coordToKey(l.y()),
                tree.coordToKey(ground - 0.5 * res), bandsOf(shape, res));
}

void findFloorEdges(const map::OccupancyMap& map, const Vec2& lo, const Vec2& hi, double z_lo,
                    double z_hi, double skip_ground, const FloorEdgeShape& shape,
                    const std::function<void(const Vec3&)>& found) {
  const octomap::OcTree& tree = *map.octree();
  const double res = map.resolution();
  const double half = 0.5 * res;
  const Bands b = bandsOf(shape, res);
  const double reach = shape.max_step + half;
  // The box in the map frame, inside what the octree addresses (a voxel of margin for the
  // neighbour columns).
  const double a = map.addressableHalfExtent() - 2.0 * res;
  const auto local = [&](const Vec3& w) -> Vec3 { return map.toLocal(w).cwiseMax(-a).cwiseMin(a); };
  const Vec3 l0 = local(Vec3(lo.x(), lo.y(), z_lo));
  const Vec3 l1 = local(Vec3(hi.x(), hi.y(), z_hi));
  const double skip = skip_ground - map.frameOrigin().z();
  const int kx0 = tree.coordToKey(l0.x()), kx1 = tree.coordToKey(l1.x());
  const int ky0 = tree.coordToKey(l0.y()), ky1 = tree.coordToKey(l1.y());
  const int kz0 = tree.coordToKey(l0.z() - half), kz1 = tree.coordToKey(l1.z() - half);
  for (int kx = kx0; kx <= kx1; ++kx) {
    for (int ky = ky0; ky <= ky1; ++ky) {
      for (int kz = kz1; kz >= kz0; --kz) {
        const double ground = tree.keyToCoord(static_cast<octomap::key_type>(kz)) + half;
        if (std::abs(ground - skip) <= reach) continue;
        if (!edgeAt(map, kx, ky, kz, b)) continue;
        found(map.toWorld(Vec3(tree.keyToCoord(static_cast<octomap::key_type>(kx)),
                               tree.keyToCoord(static_cast<octomap::key_type>(ky)),
                               ground + shape.sensor_height)));
      }
    }
  }
}

Aabb knownBox(const map::OccupancyMap& map) {
  const octomap::OcTree& tree = *map.octree();
  if (tree.size() == 0) return Aabb{map.frameOrigin(), map.frameOrigin()};
  // OctoMap's bounds are its leaves' boxes' (a pruned leaf's box is the whole of it).
  double x0 = 0.0, y0 = 0.0, z0 = 0.0, x1 = 0.0, y1 = 0.0, z1 = 0.0;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  return Aabb{map.toWorld(Vec3(x0, y0, z0)), map.toWorld(Vec3(x1, y1, z1))};
}

}  // namespace gg::explore
