#include "gg/map/occupancy_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "change_tiles.h"
#include "scan_integrator.h"
#include <octomap/AbstractOcTree.h>

#include "gg/common/atomic_file.h"
#include "gg/common/error.h"
#include "gg/map/ground_level.h"

namespace gg::map {
namespace {

void applyConfig(octomap::OcTree& tree, const MapConfig& c) {
  tree.setProbHit(c.prob_hit);
  tree.setProbMiss(c.prob_miss);
  tree.setClampingThresMin(c.clamp_min);
  tree.setClampingThresMax(c.clamp_max);
  tree.setOccupancyThres(c.occupancy_threshold);
}

// OctoMap's keys are 16 bit: coordToKeyChecked accepts [-32768, 32768) cells around the origin.
constexpr double kKeyHalfRange = 32768.0;

// The key of a map-frame coordinate, clamped to the key range (OctoMap's unchecked conversion
// wraps around); for change records, which may be supersets.
unsigned clampedKey(double local, double resolution) {
  const double k = std::floor(local / resolution) + kKeyHalfRange;
  return static_cast<unsigned>(std::clamp(k, 0.0, 2.0 * kKeyHalfRange - 1.0));
}

std::string formatVec(const Vec3& v) {
  std::ostringstream os;
  os.precision(12);
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

}  // namespace

double frameQuantum(double resolution) {
  // The smallest multiple of the resolution that is a whole number of metres (0.3 m -> 3 m), so
  // that a shifted frame keeps every grid anchored at the origin aligned: the map's cells, the
  // hull's 0.5 m down-sampling cells and the ground truth's decimetre voxels.
  for (int n = 1; n <= 10000; ++n) {
    const double q = n * resolution;
    if (q >= 1.0 - 1e-9 && std::abs(q - std::round(q)) < 1e-9 * n) return std::round(q);
  }
  return resolution;
}

OccupancyMap::OccupancyMap(const MapConfig& config, const Vec3& frame_origin) : config_(config) {
  config_.validate();
  if (!frame_origin.allFinite()) {
    throw ConfigError("map: frame origin " + formatVec(frame_origin) + " is not finite");
  }
  const double res = config_.resolution;
  origin_ = ((frame_origin / res).array().round() * res).matrix();
  tree_ = std::make_shared<octomap::OcTree>(res);
  applyConfig(*tree_, config_);
  integrator_ = std::make_shared<detail::ScanIntegrator>();
  inner_ = std::make_shared<detail::InnerUpdater>();
  changes_ = std::make_shared<detail::ChangeTiles>();
  terrain_changes_ = std::make_shared<detail::ChangeTiles>();
  if (config_.terrain_resolution > 0.0) {
    terrain_ = std::make_shared<TerrainEvidence>(config_.terrain_resolution);
  }
}

void OccupancyMap::invalidateCache() {
  integrator_->clear();
  inner_->noteAll();
  ++forget_revision_;
}

double OccupancyMap::addressableHalfExtent() const {
  // One cell of margin keeps float rounding at the range's edge out of the checked conversion.
  return (kKeyHalfRange - 1.0) * config_.resolution;
}

bool OccupancyMap::addressable(const Vec3& world) const {
  const Vec3 l = toLocal(world);
  return l.allFinite() && l.cwiseAbs().maxCoeff() < addressableHalfExtent();
}

double OccupancyMap::groundLevel(double surface_z) const {
  return gg::map::groundLevel(surface_z, config_.resolution, origin_.z());
}

Vec3 chooseFrameOrigin(const Aabb& bounds, const MapConfig& config) {
  config.validate();
  if (!bounds.min.allFinite() || !bounds.max.allFinite()) {
    throw InputError("world bounds " + formatVec(bounds.min) + " - " + formatVec(bounds.max) +
                     " are not finite");
  }
  const double res = config.resolution;
  const double limit = (kKeyHalfRange - 1.0) * res;
  // Rays carve free space up to the insertion range beyond the robot, and OctoMap drops a whole
  // ray whose end it cannot address, so the box is grown by that range (plus a cell).
  const double margin = config.max_range + res;
  const Vec3 lo = bounds.min.array() - margin, hi = bounds.max.array() + margin;
  if (lo.cwiseAbs().maxCoeff() < limit && hi.cwiseAbs().maxCoeff() < limit) return Vec3::Zero();
  const Vec3 centre = 0.5 * (bounds.min + bounds.max);
  const double q = frameQuantum(res);
  const Vec3 origin = ((centre / q).array().round() * q).matrix();
  const Vec3 half = ((hi - origin).cwiseAbs()).cwiseMax((lo - origin).cwiseAbs());
  if (half.maxCoeff() >= limit) {
    std::ostringstream os;
    os << "world bounds " << formatVec(bounds.min) << " - " << formatVec(bounds.max) << " span "
       << formatVec(bounds.max - bounds.min) << " m; with the " << margin
       << " m sensor margin the map needs +-" << half.maxCoeff()
       << " m around its frame origin, beyond OctoMap's key range of +-" << limit << " m at " << res
       << " m resolution (use a coarser resolution or a smaller world)";
    throw InputError(os.str());
  }
  return origin;
}

namespace {

// OctoMap's readers report on std::cerr: "Reading binary octree type OcTree" for every file, and
// their reasons when a file is bad. The library prints nothing of its own, so std::cerr is
// captured while a reader runs, and what it said of a failure goes into our error message.
class CerrCapture {
 public:
  CerrCapture() : previous_(std::cerr.rdbuf(captured_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(previous_); }
  CerrCapture(const CerrCapture&) = delete;
  CerrCapture& operator=(const CerrCapture&) = delete;

  // The reader's messages other than its progress line, as " (OctoMap: ...)" or "".
  std::string reasons() const {
    std::istringstream lines(captured_.str());
    std::string line, out;
    while (std::getline(lines, line)) {
      if (line.empty() || line.rfind("Reading ", 0) == 0) continue;
      out += (out.empty() ? "" : "; ") + line;
    }
    return out.empty() ? "" : " (OctoMap: " + out + ")";
  }

 private:
  std::ostringstream captured_;
  std::streambuf* previous_;
};

}  // namespace

OccupancyMap OccupancyMap::fromFile(const std::string& path, MapConfig config,
                                    const Vec3& frame_origin) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open octree file (missing or unreadable)");
  // OctoMap's readers print to stderr and return null or false on failure; they are called
  // on a stream so that the file name can be put into our own message instead.
  std::unique_ptr<octomap::OcTree> tree;
  const bool is_bt = path.size() >= 3 && path.compare(path.size() - 3, 3, ".bt") == 0;
  const CerrCapture octomap_messages;
  if (is_bt) {
    tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(in) || tree->size() == 0) {
      throw InputError(path + ": not a valid binary octree (.bt): truncated or wrong format" +
                       octomap_messages.reasons());
    }
  } else {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(in));
    if (!any) {
      throw InputError(path + ": not a valid octree file (.ot): truncated or wrong format" +
                       octomap_messages.reasons());
    }
    auto* occ = dynamic_cast<octomap::OcTree*>(any.get());
    if (occ == nullptr) {
      throw InputError(path + ": holds a " + any->getTreeType() + ", expected an OcTree");
    }
    any.release();
    tree.reset(occ);
  }
  config.resolution = tree->getResolution();
  OccupancyMap map(config, frame_origin);
  map.tree_ = std::shared_ptr<octomap::OcTree>(tree.release());
  // The file's log-odds are kept; only the thresholds used for classification come from config.
  applyConfig(*map.tree_, map.config_);
  map.invalidateCache();
  return map;
}

void OccupancyMap::insertScan(const std::vector<Vec3>& points, const Vec3& origin,
                              bool update_inner) {
  // Converted to the map frame in double precision first, so that far coordinates keep their
  // centimetres when OctoMap narrows them to float.
  const Vec3 lo = toLocal(origin);
  const octomap::point3d o(static_cast<float>(lo.x()), static_cast<float>(lo.y()),
                           static_cast<float>(lo.z()));
  if (fast_insert_ && detail::ScanIntegrator::supports(*tree_)) {
    // The integrator stamps the tile of every voxel whose state the scan changes.
    integrator_->insert(*tree_, points, origin_, o, config_.max_range, *inner_, *changes_,
                        revision_ + 1, config_.keep_occupied);
  } else {
    octomap::Pointcloud& cloud = scratch_;
    cloud.clear();
    for (const Vec3& w : points) {
      const Vec3 p = toLocal(w);
      cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                      static_cast<float>(p.z()));
    }
    // Lazy evaluation with discretisation is 1.6-2x faster; inner nodes must then be refreshed,
    // or FCL, which prunes its descent on inner values, would not see the new obstacles.
    if (config_.keep_occupied) {
      insertKeepingOccupied(cloud, o);
    } else {
      tree_->insertPointCloud(cloud, o, config_.max_range, /*lazy_eval=*/true,
                              /*discretize=*/true);
    }
    // The integrator has not seen these writes, so what it remembers may be stale, and the
    // written keys are not known: the next inner refresh is a whole-tree pass.
    integrator_->clear();
    inner_->noteAll();
    // Every ray runs from the origin towards its point (shortened at max range), so the box of
    // the origin and the points holds every voxel the scan writes; one key of margin each side
    // covers the float rounding of OctoMap's ray walk.
    Vec2 box_lo = lo.head<2>(), box_hi = lo.head<2>();
    for (const Vec3& w : points) {
      const Vec2 p = toLocal(w).head<2>();
      box_lo = box_lo.cwiseMin(p);
      box_hi = box_hi.cwiseMax(p);
    }
    const double res = config_.resolution;
    changes_->mark(clampedKey(box_lo.x() - res, res), clampedKey(box_hi.x() + res, res),
                   clampedKey(box_lo.y() - res, res), clampedKey(box_hi.y() + res, res),
                   revision_ + 1);
  }
  if (terrain_) insertTerrain(points, lo);
  if (update_inner) updateInner();
  ++revision_;
}

void OccupancyMap::insertTerrain(const std::vector<Vec3>& points, const Vec3& origin_local) {
  // The rays as the octree takes them: a point beyond max_range is a miss at max_range. Every
  // change counts for lastChange(): the classifier's verdict may flip on a millimetre (a pass
  // crossing the evidence depth), and a remembered motion must not outlive it.
  constexpr double kChangeTolerance = 0.0;
  terrain_changed_.clear();
  for (const Vec3& w : points) {
    const Vec3 p = toLocal(w);
    const Vec3 d = p - origin_local;
    const double len = d.norm();
    const bool hit = len <= config_.max_range;
    const Vec3 end = hit ? p : Vec3(origin_local + d * (config_.max_range / len));
    terrain_->insertRay(origin_local, end, hit, kChangeTolerance, terrain_changed_);
  }
  markTerrainChanged();
}

void OccupancyMap::markTerrainChanged() {
  const double res = config_.resolution;
  for (const TerrainEvidence::Index& i : terrain_changed_) {
    const unsigned kx = clampedKey(terrain_->centre(i.x), res);
    const unsigned ky = clampedKey(terrain_->centre(i.y), res);
    terrain_changes_->mark(kx, kx, ky, ky, revision_ + 1);
  }
}

void OccupancyMap::insertFootprintPass(const Vec2& xy, double radius, double ground_z,
                                       double height, double sensor_z) {
  if (!terrain_) return;
  const Vec3 c = toLocal(Vec3(xy.x(), xy.y(), ground_z));
  const double sensor_local = sensor_z - origin_.z();
  terrain_changed_.clear();
  terrain_->forEachCellOverlapping(terrain_->index(c.x() - radius), terrain_->index(c.x() + radius),
                                   terrain_->index(c.y() - radius), terrain_->index(c.y() + radius),
                                   c.head<2>(), radius, [&](std::int64_t ix, std::int64_t iy) {
                                     terrain_->insertPass(ix, iy, c.z() + height, sensor_local,
                                                          terrain_changed_);
                                     return true;
                                   });
  if (terrain_changed_.empty()) return;
  markTerrainChanged();
  ++revision_;
}

void OccupancyMap::insertKeepingOccupied(const octomap::Pointcloud& cloud,
                                         const octomap::point3d& origin) {
  // insertPointCloud's own steps (discrete update, misses, then hits, lazily), except that a
  // miss on an occupied voxel is skipped (MapConfig::keep_occupied).
  octomap::KeySet free_cells, occupied_cells;
  tree_->computeDiscreteUpdate(cloud, origin, free_cells, occupied_cells, config_.max_range);
  for (const octomap::OcTreeKey& k : free_cells) {
    const octomap::OcTreeNode* node = tree_->search(k);
    if (node == nullptr || !tree_->isNodeOccupied(node)) tree_->updateNode(k, false, true);
  }
  for (const octomap::OcTreeKey& k : occupied_cells) tree_->updateNode(k, true, true);
}

void OccupancyMap::updateInner() {
  if (inner_->pending()) inner_->apply(*tree_);
}

bool OccupancyMap::innerPending() const { return inner_->pending(); }

void OccupancyMap::setCells(const std::vector<Vec3>& points, CellState state, bool update_inner) {
  integrator_->beginWrites(*tree_);
  for (const Vec3& w : points) {
    const Vec3 p = toLocal(w);
    octomap::OcTreeKey key;
    if (!tree_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) continue;
    if (cellState(key) != state) changes_->mark(key[0], key[0], key[1], key[1], revision_ + 1);
    if (state == CellState::kUnknown) {
      tree_->deleteNode(key);
    } else {
      const float v = state == CellState::kOccupied ? tree_->getClampingThresMaxLog()
                                                    : tree_->getClampingThresMinLog();
      tree_->setNodeValue(key, v, /*lazy_eval=*/true);
    }
    // deleteNode() refreshes the ancestors itself; noting the key as well costs one more refresh.
    inner_->note(key);
    // Each write changes only this key's voxel (see ScanIntegrator), so the rest stays exact.
    integrator_->noteSet(key, state);
  }
  integrator_->noteWritesDone(*tree_);
  inner_->noteWritesDone(*tree_);
  if (state == CellState::kUnknown) ++forget_revision_;
  if (update_inner) updateInner();
  ++revision_;
}

void OccupancyMap::changedTiles(std::uint64_t since, std::vector<std::uint32_t>& out) const {
  changes_->since(since, out);
}

std::uint64_t OccupancyMap::lastChange(const Vec2& lo, const Vec2& hi) const {
  const double res = config_.resolution;
  const Vec3 a = toLocal(Vec3(lo.x(), lo.y(), 0.0)), b = toLocal(Vec3(hi.x(), hi.y(), 0.0));
  const unsigned x0 = clampedKey(a.x(), res), x1 = clampedKey(b.x(), res);
  const unsigned y0 = clampedKey(a.y(), res), y1 = clampedKey(b.y(), res);
  return std::max(changes_->latest(x0, x1, y0, y1), terrain_changes_->latest(x0, x1, y0, y1));
}

CellState OccupancyMap::cellState(const Vec3& w) const {
  const Vec3 p = toLocal(w);
  octomap::OcTreeKey key;
  if (!tree_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) return CellState::kUnknown;
  return cellState(key);
}

CellState OccupancyMap::cellState(const octomap::OcTreeKey& key) const {
  const octomap::OcTreeNode* node = tree_->search(key);
  if (node == nullptr) return CellState::kUnknown;
  return tree_->isNodeOccupied(node) ? CellState::kOccupied : CellState::kFree;
}

KnownVolume OccupancyMap::knownVolume(const Aabb& world_box) const {
  KnownVolume v;
  if (tree_->size() == 0) return v;
  const Aabb box{toLocal(world_box.min), toLocal(world_box.max)};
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

bool writeOctreeFile(const octomap::OcTree& tree, const Vec3& frame_origin,
                     const std::string& path) {
  namespace fs = std::filesystem;
  const std::string frame = path + ".frame.yaml";
  const bool world_frame = frame_origin.isZero();
  std::error_code ec;
  if (world_frame) {
    fs::remove(frame, ec);
  } else {
    writeStreamAtomic(frame, [&](std::ostream& f) {
      f.precision(17);
      f << "# " << fs::path(path).filename().string()
        << " is in a local frame (OctoMap's keys cannot hold these world coordinates):\n"
        << "# add frame_origin to its coordinates to get world coordinates.\n"
        << "frame_origin: [" << frame_origin.x() << ", " << frame_origin.y() << ", "
        << frame_origin.z() << "]\n";
    });
  }
  try {
    commitFileAtomic(path, [&](const std::string& tmp) { return tree.writeBinaryConst(tmp); });
  } catch (const InputError&) {
    // A frame file without its octree would describe a file that is not there.
    if (!world_frame) fs::remove(frame, ec);
    throw;
  }
  return world_frame;
}

bool OccupancyMap::writeBinary(const std::string& path) const {
  return writeOctreeFile(*tree_, origin_, path);
}

}  // namespace gg::map
