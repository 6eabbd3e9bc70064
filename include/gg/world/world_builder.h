#ifndef GG_WORLD_WORLD_BUILDER_H_
#define GG_WORLD_WORLD_BUILDER_H_

#include "gg/world/ground_truth.h"
#include "gg/world/world_spec.h"

namespace gg::world {

/// Voxelizes a primitive world into a ground truth at spec.resolution.
///
/// A cell is occupied when its open box overlaps a primitive (exact separating-axis tests for the
/// oriented rectangles of walls, rails and ramps; disc overlap for cylinders, shrubs and cones),
/// so thin rails never fall between cell centres. Order: floor, ditches (remove the floor and lay
/// a bottom), steps and ramps (raise the ground), then walls with their door openings, boxes,
/// cylinders, railings and shrubs. The start's sensor hint is floor_height + 0.75 m.
/// @throws ConfigError when the spec is invalid.
GroundTruth buildWorld(const WorldSpec& spec);

}  // namespace gg::world

#endif  // GG_WORLD_WORLD_BUILDER_H_
