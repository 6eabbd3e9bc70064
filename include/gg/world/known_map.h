#ifndef GG_WORLD_KNOWN_MAP_H_
#define GG_WORLD_KNOWN_MAP_H_

#include "gg/common/types.h"
#include "gg/map/occupancy_map.h"
#include "gg/world/ground_truth.h"

namespace gg::world {

/// Writes the ground truth into the map as if the region had been fully observed: a map cell is
/// occupied when any ground-truth cell inside it is solid (occupied or unknown), free otherwise.
/// Map cells whose centre lies outside the ground truth are left untouched. For tests,
/// benchmarks' map snapshots and the robot's knowledge of the floor it stands on.
void observeGroundTruth(const GroundTruth& truth, const Aabb& region, map::OccupancyMap& map);

}  // namespace gg::world

#endif  // GG_WORLD_KNOWN_MAP_H_
