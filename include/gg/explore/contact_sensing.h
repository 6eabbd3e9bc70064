#ifndef GG_EXPLORE_CONTACT_SENSING_H_
#define GG_EXPLORE_CONTACT_SENSING_H_

#include <vector>

#include "gg/common/types.h"
#include "gg/map/robot_config.h"
#include "gg/world/dense_grid.h"

namespace gg::explore {

/// What the robot's bumper and wheels report when the ground truth refuses a step to `at`
/// (x, y) from a pose on ground `ground_z`: ground-truth cell centres inside the body's
/// footprint disc (radius + half a cell).
struct Contact {
  /// Occupied cells the body would meet: above the ground clearance, up to the body's top.
  std::vector<Vec3> occupied;
  /// Free cells below the ground, down to max_step plus one map voxel (the pit the wheels
  /// would drop into), so the map learns the true floor there.
  std::vector<Vec3> free;
};

/// The contact at a refused position. `map_resolution` sets how deep below the ground the
/// wheels feel (max_step + one map voxel), so that the robot's coarser map learns the drop.
Contact senseContact(const world::DenseGrid& truth, const map::RobotConfig& robot, double ground_z,
                     double map_resolution, const Vec2& at);

}  // namespace gg::explore

#endif  // GG_EXPLORE_CONTACT_SENSING_H_
