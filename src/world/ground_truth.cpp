#include "gg/world/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <octomap/OcTree.h>

#include "gg/common/error.h"
#include "gg/map/occupancy_map.h"

namespace gg::world {

GroundTruth::GroundTruth(std::string name, DenseGrid grid, const Pose2& start,
                         std::optional<double> start_probe_z)
    : name_(std::move(name)),
      grid_(std::move(grid)),
      start_(start),
      start_probe_z_(start_probe_z) {}

Vec3 GroundTruth::frameOrigin() const {
  map::MapConfig c;
  c.resolution = grid_.resolution();
  c.max_range = grid_.resolution();  // the ground truth is never scanned into: no ray margin
  return map::chooseFrameOrigin(bounds(), c);
}

std::shared_ptr<octomap::OcTree> GroundTruth::toOctree() const {
  auto tree = std::make_shared<octomap::OcTree>(grid_.resolution());
  const Vec3 frame = frameOrigin();
  const Index3 shift = (frame / grid_.resolution()).array().round().cast<int>().matrix();
  const float occupied = tree->getClampingThresMaxLog();
  const Index3& d = grid_.dims();
  constexpr int kKeyOffset = 32768;  // octomap's tree_max_val at the default depth of 16
  for (int k = 0; k < d.z(); ++k) {
    for (int j = 0; j < d.y(); ++j) {
      for (int i = 0; i < d.x(); ++i) {
        const Index3 l(i, j, k);
        if (grid_.at(l) != CellState::kOccupied) continue;
        const Index3 g = grid_.origin() - shift + l + Index3::Constant(kKeyOffset);
        tree->setNodeValue(octomap::OcTreeKey(g.x(), g.y(), g.z()), occupied, /*lazy_eval=*/true);
      }
    }
  }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

void GroundTruth::writeOctree(const std::string& path) const {
  map::writeOctreeFile(*toOctree(), frameOrigin(), path);
}

const char* toString(UnknownCells u) {
  switch (u) {
    case UnknownCells::kUnobserved:
      return "unobserved";
    case UnknownCells::kOpaque:
      return "occupied";
    case UnknownCells::kFree:
      return "free";
  }
  return "invalid";
}

bool GroundTruth::scanHoleNear(double x, double y, double radius) const {
  if (!scan_floor_ || scan_floor_->hole_left.empty()) return false;
  const double res = grid_.resolution();
  const Vec3 lo = grid_.bounds().min;
  const int nx = grid_.dims().x(), ny = grid_.dims().y();
  const int i0 = static_cast<int>(std::floor((x - radius - lo.x()) / res));
  const int i1 = static_cast<int>(std::floor((x + radius - lo.x()) / res));
  const int j0 = static_cast<int>(std::floor((y - radius - lo.y()) / res));
  const int j1 = static_cast<int>(std::floor((y + radius - lo.y()) / res));
  for (int j = std::max(0, j0); j <= std::min(ny - 1, j1); ++j) {
    for (int i = std::max(0, i0); i <= std::min(nx - 1, i1); ++i) {
      if (!scan_floor_->hole_left[static_cast<std::size_t>(j) * nx + i]) continue;
      // The disc overlaps the column's square.
      const double cx = lo.x() + i * res, cy = lo.y() + j * res;
      const double ex = std::max({cx - x, 0.0, x - (cx + res)});
      const double ey = std::max({cy - y, 0.0, y - (cy + res)});
      if (ex * ex + ey * ey < radius * radius) return true;
    }
  }
  return false;
}

bool hasFreeLeaf(const octomap::OcTree& tree) {
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) return true;
  }
  return false;
}

GroundTruth groundTruthFromOctree(const octomap::OcTree& tree, UnknownCells unknown,
                                  const std::string& name, const Pose2& start,
                                  std::optional<double> start_probe_z,
                                  const ScanFloorConfig& floor) {
  if (tree.size() == 0) throw InputError(name + ": the octree is empty");
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  const double res = tree.getResolution();
  // One spare cell on every side keeps rays that leave the known volume inside the grid. The
  // never-observed cells stay kUnknown until the floor model has told holes the scan never saw
  // into from drops it saw; with UnknownCells::kFree they become free after it.
  DenseGrid grid(res, Vec3(x0 - res, y0 - res, z0 - res), Vec3(x1 + res, y1 + res, z1 + res),
                 CellState::kUnknown);
  const Index3& d = grid.dims();
  // The spare border is not observed: it is empty so that rays and the flood fill end cleanly.
  for (int k = 0; k < d.z(); ++k) {
    for (int j = 0; j < d.y(); ++j) {
      for (int i = 0; i < d.x(); ++i) {
        if (i == 0 || j == 0 || k == 0 || i == d.x() - 1 || j == d.y() - 1 || k == d.z() - 1) {
          grid.set(Index3(i, j, k), CellState::kFree);
        }
      }
    }
  }
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const CellState s = tree.isNodeOccupied(*it) ? CellState::kOccupied : CellState::kFree;
    const double half = 0.5 * it.getSize();
    const Vec3 c(it.getX(), it.getY(), it.getZ());
    const Index3 lo = grid.globalIndex(c - Vec3::Constant(half - 0.5 * res)) - grid.origin();
    const Index3 hi = grid.globalIndex(c + Vec3::Constant(half - 0.5 * res)) - grid.origin();
    for (int k = lo.z(); k <= hi.z(); ++k) {
      for (int j = lo.y(); j <= hi.y(); ++j) {
        for (int i = lo.x(); i <= hi.x(); ++i) {
          const Index3 l(i, j, k);
          if (grid.inBounds(l)) grid.set(l, s);
        }
      }
    }
  }
  ScanFloorConfig::Model model = floor.model;
  if (model == ScanFloorConfig::Model::kAuto) {
    model = hasFreeLeaf(tree) ? ScanFloorConfig::Model::kScan : ScanFloorConfig::Model::kNone;
  }
  std::optional<ScanFloorReport> report;
  if (model == ScanFloorConfig::Model::kScan) {
    report = applyScanFloor(grid, start, start_probe_z, floor);
  }
  if (unknown == UnknownCells::kFree) {
    for (int k = 0; k < d.z(); ++k) {
      for (int j = 0; j < d.y(); ++j) {
        for (int i = 0; i < d.x(); ++i) {
          if (grid.at(Index3(i, j, k)) == CellState::kUnknown) {
            grid.set(Index3(i, j, k), CellState::kFree);
          }
        }
      }
    }
  }
  GroundTruth truth(name, std::move(grid), start, start_probe_z);
  truth.setUnknownCells(unknown);
  if (report) truth.setScanFloor(std::move(*report));
  return truth;
}

}  // namespace gg::world
