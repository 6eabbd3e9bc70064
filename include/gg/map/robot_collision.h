#ifndef GG_MAP_ROBOT_COLLISION_H_
#define GG_MAP_ROBOT_COLLISION_H_

#include <memory>

#include "gg/common/types.h"
#include "gg/map/robot_config.h"

namespace octomap {
class OcTree;
}

namespace gg::map {

/// Robot body versus map collision with FCL (fcl::OcTree over the shared octomap).
///
/// FCL is an implementation detail (pimpl), so users of gg::map never include FCL headers.
/// FCL only sees known occupied cells: unknown space counts as free, which StateClassifier
/// checks separately. Thread safety: collides() is const and allocation free; it may run on many
/// threads as long as nobody writes the octree meanwhile.
class RobotCollision {
 public:
  /// @param[in] tree the map's octree, shared (FCL keeps the pointer and sees later updates).
  /// @param[in] occupancy_threshold probability at or above which a cell is occupied; FCL's own
  ///            thresholds are set to it so that FCL and OctoMap agree.
  RobotCollision(std::shared_ptr<const octomap::OcTree> tree, const RobotConfig& robot,
                 double occupancy_threshold);
  ~RobotCollision();
  RobotCollision(RobotCollision&&) noexcept;
  RobotCollision& operator=(RobotCollision&&) noexcept;

  /// True when the body, centred at `body_center` with heading `yaw`, overlaps an occupied cell.
  bool collides(const Vec3& body_center, double yaw) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gg::map

#endif  // GG_MAP_ROBOT_COLLISION_H_
