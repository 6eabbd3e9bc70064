#ifndef GG_WORLD_GROUND_TRUTH_H_
#define GG_WORLD_GROUND_TRUTH_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "gg/common/types.h"
#include "gg/world/dense_grid.h"
#include "gg/world/scan_floor.h"

namespace octomap {
class OcTree;
}

namespace gg::world {

/// What the never-observed cells of a real-data octree are in the simulation (`source.unknown`).
enum class UnknownCells : std::uint8_t {
  /// Recommended for scanned maps: unknown to the robot, as to the map's maker. A LiDAR ray
  /// that reaches one ends there without a return (no point: the robot learns nothing there),
  /// and the flood fill lets the map's own observed cells decide: only occupied cells are
  /// obstacles or ground, a column without observed ground is unobserved floor, assumed level
  /// while enough of the footprint has observed ground (RobotConfig::min_floor_support, as the
  /// classifier's assume_level). Floor holes and speckle of a real scan neither block nor drop.
  kUnobserved,
  /// Solid for the LiDAR (an opaque return) and the flood fill: a closed, pessimistic building.
  kOpaque,
  /// Free: for octrees that store only occupied cells (graphgain's own ground_truth.bt).
  kFree
};

/// "unobserved", "occupied" (kOpaque, the YAML spelling) or "free".
const char* toString(UnknownCells u);

/// The simulated world: a dense voxel grid (what the LiDAR ray-casts), the start pose and a
/// height hint for the start's sensor. Unknown cells can only come from real-data files; the
/// LiDAR treats them as opaque.
class GroundTruth {
 public:
  GroundTruth() = default;
  /// @param[in] start_probe_z a height at or above the start's floor and below anything above
  ///            it (e.g. floor + sensor height); the start's ground is searched down from it.
  ///            Without one (real maps carry no start height) the start stands on the lowest
  ///            standable surface of its column (see analyzeFloor).
  GroundTruth(std::string name, DenseGrid grid, const Pose2& start,
              std::optional<double> start_probe_z);

  const std::string& name() const { return name_; }
  const DenseGrid& grid() const { return grid_; }
  const Pose2& start() const { return start_; }
  const std::optional<double>& startProbeZ() const { return start_probe_z_; }
  /// What the grid's kUnknown cells mean (kOpaque unless set).
  UnknownCells unknownCells() const { return unknown_cells_; }
  void setUnknownCells(UnknownCells u) { unknown_cells_ = u; }
  /// What the scan floor model did (groundTruthFromOctree), or nullopt when it did not run.
  const std::optional<ScanFloorReport>& scanFloor() const { return scan_floor_; }
  void setScanFloor(ScanFloorReport r) { scan_floor_ = std::move(r); }
  /// Whether the robot standing at (x, y) would have a hole of the scan that the floor model left
  /// (ScanFloorReport::hole_left) under its footprint disc of the given radius: a ground-truth
  /// refusal there is the scan's hole, not a collision. False without the model.
  bool scanHoleNear(double x, double y, double radius) const;
  double resolution() const { return grid_.resolution(); }
  Aabb bounds() const { return grid_.bounds(); }

  /// An octree at the grid's resolution holding the occupied cells (free space is left
  /// unknown, so reload such a file with unknown treated as free), in the frame of frameOrigin().
  std::shared_ptr<octomap::OcTree> toOctree() const;
  /// Origin of the frame toOctree() uses: zero when the world fits OctoMap's key range at the
  /// grid's resolution, else the bounds' centre on the grid (map::chooseFrameOrigin).
  Vec3 frameOrigin() const;
  /// Writes toOctree() as a .bt file; the file appears only once complete (temp + rename). A
  /// world beyond OctoMap's key range at the grid's resolution is written in a local frame (see
  /// frameOrigin) and `<path>.frame.yaml` records the origin to add.
  /// @throws InputError naming the path when it cannot be written.
  void writeOctree(const std::string& path) const;

 private:
  std::string name_;
  DenseGrid grid_;
  Pose2 start_;
  std::optional<double> start_probe_z_;
  UnknownCells unknown_cells_ = UnknownCells::kOpaque;
  std::optional<ScanFloorReport> scan_floor_;
};

/// Whether the tree holds a free leaf: a scan's octree does, one that stores only obstacles
/// (graphgain's own ground_truth.bt) does not. The `auto` choice of `source.unknown` and of
/// `source.floor.model` both rest on it.
bool hasFreeLeaf(const octomap::OcTree& tree);

/// Converts an OctoMap octree into a ground truth; pruned leaves are expanded into grid cells.
/// Never-observed cells stay kUnknown (kUnobserved, kOpaque) or become free (kFree); the ground
/// truth records the policy for the LiDAR and the flood fill. The floor model (`floor`, kAuto =
/// kScan for a tree that holds free cells, i.e. a scan) then reads the scan's floor
/// (applyScanFloor) and its report is kept (GroundTruth::scanFloor).
/// @throws InputError when the tree is empty; ConfigError from applyScanFloor.
GroundTruth groundTruthFromOctree(const octomap::OcTree& tree, UnknownCells unknown,
                                  const std::string& name, const Pose2& start,
                                  std::optional<double> start_probe_z,
                                  const ScanFloorConfig& floor = ScanFloorConfig());

}  // namespace gg::world

#endif  // GG_WORLD_GROUND_TRUTH_H_
