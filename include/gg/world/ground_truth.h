#ifndef GG_WORLD_GROUND_TRUTH_H_
#define GG_WORLD_GROUND_TRUTH_H_

#include <memory>
#include <optional>
#include <string>

#include "gg/common/types.h"
#include "gg/world/dense_grid.h"

namespace octomap {
class OcTree;
}

namespace gg::world {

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
};

/// Converts an OctoMap octree into a ground truth; pruned leaves are expanded into grid cells.
/// @param[in] unknown_is_occupied whether never-observed cells stay kUnknown, which the LiDAR and
///            the flood fill treat as solid (real scans: the closest
///            to a closed building), or become free (our own ground_truth.bt files).
/// @throws InputError when the tree is empty.
GroundTruth groundTruthFromOctree(const octomap::OcTree& tree, bool unknown_is_occupied,
                                  const std::string& name, const Pose2& start,
                                  std::optional<double> start_probe_z);

}  // namespace gg::world

#endif  // GG_WORLD_GROUND_TRUTH_H_
