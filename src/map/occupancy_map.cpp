#include "gg/map/occupancy_map.h"

#include <algorithm>
#include <fstream>

#include <octomap/AbstractOcTree.h>

#include "gg/common/error.h"

namespace gg::map {
namespace {

void applyConfig(octomap::OcTree& tree, const MapConfig& c) {
  tree.setProbHit(c.prob_hit);
  tree.setProbMiss(c.prob_miss);
  tree.setClampingThresMin(c.clamp_min);
  tree.setClampingThresMax(c.clamp_max);
  tree.setOccupancyThres(c.occupancy_threshold);
}

}  // namespace

OccupancyMap::OccupancyMap(const MapConfig& config) : config_(config) {
  config_.validate();
  tree_ = std::make_shared<octomap::OcTree>(config_.resolution);
  applyConfig(*tree_, config_);
}

OccupancyMap OccupancyMap::fromFile(const std::string& path, MapConfig config) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open octree file (missing or unreadable)");
  // OctoMap's readers print to stderr and return null or false on failure; they are called
  // on a stream so that the file name can be put into our own message instead.
  std::unique_ptr<octomap::OcTree> tree;
  const bool is_bt = path.size() >= 3 && path.compare(path.size() - 3, 3, ".bt") == 0;
  if (is_bt) {
    tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(in) || tree->size() == 0) {
      throw InputError(path + ": not a valid binary octree (.bt): truncated or wrong format");
    }
  } else {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(in));
    if (!any) throw InputError(path + ": not a valid octree file (.ot): truncated or wrong format");
    auto* occ = dynamic_cast<octomap::OcTree*>(any.get());
    if (occ == nullptr) {
      throw InputError(path + ": holds a " + any->getTreeType() + ", expected an OcTree");
    }
    any.release();
    tree.reset(occ);
  }
  config.resolution = tree->getResolution();
  OccupancyMap map(config);
  map.tree_ = std::shared_ptr<octomap::OcTree>(tree.release());
  // The file's log-odds are kept; only the thresholds used for classification come from config.
  applyConfig(*map.tree_, map.config_);
  return map;
}

void OccupancyMap::insertScan(const std::vector<Vec3>& points, const Vec3& origin) {
  octomap::Pointcloud& cloud = scratch_;
  cloud.clear();
  for (const Vec3& p : points) {
    cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                    static_cast<float>(p.z()));
  }
  const octomap::point3d o(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                           static_cast<float>(origin.z()));
  // Lazy evaluation with discretisation is 1.6-2x faster; inner nodes must then be refreshed,
  // or FCL, which prunes its descent on inner values, would not see the new obstacles.
  tree_->insertPointCloud(cloud, o, config_.max_range, /*lazy_eval=*/true, /*discretize=*/true);
  tree_->updateInnerOccupancy();
  ++revision_;
}

void OccupancyMap::setCells(const std::vector<Vec3>& points, CellState state) {
  for (const Vec3& p : points) {
    octomap::OcTreeKey key;
    if (!tree_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) continue;
    if (state == CellState::kUnknown) {
      tree_->deleteNode(key);
    } else {
      const float v = state == CellState::kOccupied ? tree_->getClampingThresMaxLog()
                                                    : tree_->getClampingThresMinLog();
      tree_->setNodeValue(key, v, /*lazy_eval=*/true);
    }
  }
  tree_->updateInnerOccupancy();
  ++revision_;
}

CellState OccupancyMap::cellState(const Vec3& p) const {
  octomap::OcTreeKey key;
  if (!tree_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) return CellState::kUnknown;
  return cellState(key);
}

CellState OccupancyMap::cellState(const octomap::OcTreeKey& key) const {
  const octomap::OcTreeNode* node = tree_->search(key);
  if (node == nullptr) return CellState::kUnknown;
  return tree_->isNodeOccupied(node) ? CellState::kOccupied : CellState::kFree;
}

KnownVolume OccupancyMap::knownVolume(const Aabb& box) const {
  KnownVolume v;
  if (tree_->size() == 0) return v;
  const octomap::point3d lo(static_cast<float>(box.min.x()), static_cast<float>(box.min.y()),
                            static_cast<float>(box.min.z()));
  const octomap::point3d hi(static_cast<float>(box.max.x()), static_cast<float>(box.max.y()),
                            static_cast<float>(box.max.z()));
  for (auto it = tree_->begin_leafs_bbx(lo, hi), end = tree_->end_leafs_bbx(); it != end; ++it) {
    // Pruned leaves can be larger than the box, so each leaf's cube is clipped to it.
    const double half = 0.5 * it.getSize();
    const Vec3 c(it.getX(), it.getY(), it.getZ());
    double vol = 1.0;
    for (int a = 0; a < 3; ++a) {
      const double ext = std::min(c[a] + half, box.max[a]) - std::max(c[a] - half, box.min[a]);
      vol *= std::max(0.0, ext);
    }
    if (tree_->isNodeOccupied(*it)) {
      v.occupied += vol;
    } else {
      v.free += vol;
    }
  }
  return v;
}

}  // namespace gg::map
