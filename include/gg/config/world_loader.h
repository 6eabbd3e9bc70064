#ifndef GG_CONFIG_WORLD_LOADER_H_
#define GG_CONFIG_WORLD_LOADER_H_

#include <optional>
#include <string>

#include "gg/world/ground_truth.h"
#include "gg/world/world_spec.h"

namespace gg::config {

/// Parses a YAML world file (the format is documented in configs/worlds/README.md).
/// Unknown keys, wrong types, negative or NaN sizes are rejected.
/// @throws InputError when the file is missing or not valid YAML; ConfigError naming the file and
///         the key for anything else.
world::WorldSpec loadWorldSpec(const std::string& path);

/// Optional overrides for loadWorld: a start pose (x, y, yaw) and a sensor-height hint.
struct WorldOverrides {
  std::optional<Pose2> start;
  std::optional<double> start_probe_z;
  std::optional<double> mesh_resolution;
};

/// Loads a ground truth from a YAML world (primitives, or a `source` file), an octree file
/// (.bt, .ot; never-observed cells as `source.unknown: auto`: unobserved in a scan's octree,
/// free in a file that stores only occupied cells) or a mesh (.stl, .obj, .ply; surface voxels at
/// 0.1 m). Octree and mesh files need overrides.start, as they carry no start pose.
/// @throws InputError or ConfigError naming the file and the problem.
world::GroundTruth loadWorld(const std::string& path, const WorldOverrides& overrides = {});

}  // namespace gg::config

#endif  // GG_CONFIG_WORLD_LOADER_H_
