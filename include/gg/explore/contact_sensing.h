#ifndef GG_EXPLORE_CONTACT_SENSING_H_
#define GG_EXPLORE_CONTACT_SENSING_H_

#include <optional>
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

/// The repeated-refusal rule. A step refused within one map voxel of an earlier refusal (in
/// `earlier`) is one that what the robot touched did not explain to its map (the ground truth
/// refused the footprint, not a body contact the map now holds), and the planner would choose
/// it forever. The way ahead then becomes an obstacle: the returned point, at body height on
/// the ray from `from` to `at`, one map voxel and a half beyond the footprint radius (one voxel
/// clear of the robot's own body), is to be marked occupied. nullopt for a first refusal and
/// for a refusal at the robot's own position (no direction).
/// The obstacle repeatedRefusalBlock() places, for any refusal: the point at body height on the
/// ray from `from` to `at`, one map voxel and a half beyond the footprint radius; nullopt when
/// `at` is `from`.
std::optional<Vec3> blockAhead(const Vec2& from, const Vec2& at, double ground_z,
                               const map::RobotConfig& robot, double map_resolution);

std::optional<Vec3> repeatedRefusalBlock(const std::vector<Vec2>& earlier, const Vec2& from,
                                         const Vec2& at, double ground_z,
                                         const map::RobotConfig& robot, double map_resolution);

}  // namespace gg::explore

#endif  // GG_EXPLORE_CONTACT_SENSING_H_
