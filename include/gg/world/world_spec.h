#ifndef GG_WORLD_WORLD_SPEC_H_
#define GG_WORLD_WORLD_SPEC_H_

#include <optional>
#include <string>
#include <vector>

#include "gg/common/types.h"
#include "gg/world/ground_truth.h"
#include "gg/world/scan_floor.h"
#include "gg/world/terrain.h"

namespace gg::world {

/// A door opening in a wall, measured along the wall from its start point.
struct DoorSpec {
  double at = 0.0;      ///< Distance of the opening's centre from the wall start (m).
  double width = 1.0;   ///< Opening width (m).
  double height = 2.1;  ///< Opening height above the floor (m).
};

/// A straight wall segment standing on the floor.
struct WallSpec {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  double thickness = 0.2;
  double height = 2.5;
  std::vector<DoorSpec> doors;
  /// Height of the surface it stands on (YAML `base`); default the floor's height.
  std::optional<double> base;
};

/// A solid axis-aligned box (furniture, pillars, raised platforms).
struct BoxSpec {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

/// A vertical cylinder (pillar, tree trunk) standing on the floor.
struct CylinderSpec {
  Vec2 center = Vec2::Zero();
  double radius = 0.2;
  double height = 2.5;
  /// Height of the surface it stands on (YAML `base`); default the floor's height.
  std::optional<double> base;
};

/// A railing: posts plus horizontal rails. The LiDAR sees through the gaps between rails while
/// the robot's body cannot pass.
struct RailingSpec {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  double post_spacing = 1.2;           ///< Distance between posts (m).
  double post_size = 0.08;             ///< Square post edge (m).
  double height = 1.1;                 ///< Post height (m).
  std::vector<double> rails = {0.35};  ///< Rail centre heights above the floor (m).
  double rail_thickness = 0.06;        ///< Rail cross-section edge (m).
  /// Height of the surface it stands on (YAML `base`); default the floor's height.
  std::optional<double> base;
};

/// A shrub or traffic cone: lower than the sensor, taller than the step limit.
struct ShrubSpec {
  enum class Kind { kShrub, kCone };
  Kind kind = Kind::kShrub;
  Vec2 center = Vec2::Zero();
  double radius = 0.4;  ///< Radius at the base (m).
  double height = 0.5;
  /// Height of the surface it stands on (YAML `base`); default the floor's height.
  std::optional<double> base;
};

/// A raised step or platform: the floor inside the rectangle is `height` higher.
struct StepSpec {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
  double height = 0.4;
  /// Height of the surface it stands on (YAML `base`); default the floor's height.
  std::optional<double> base;
};

/// A ditch: the floor inside the rectangle is removed down to `depth` below the floor.
struct DitchSpec {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
  double depth = 1.0;
};

/// A ramp rising linearly from `from` to `to` by `rise`, `width` wide.
struct RampSpec {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  double width = 1.5;
  double rise = 0.5;
  /// Height its low end starts from (YAML `base`); default the floor's height.
  std::optional<double> base;
  /// Unset: solid from `base` up to its surface (a wedge). Set: a sloped slab this thick under
  /// its surface, with space below (a garage ramp between decks).
  std::optional<double> thickness;
};

/// A rectangular hole in a slab (a ramp well, an atrium, a stairwell).
struct OpeningSpec {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
};

/// A horizontal deck at any height (a storey's floor, a mezzanine): solid from `z - thickness`
/// to `z` over the rectangle, except in its openings.
struct SlabSpec {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
  double z = 3.0;  ///< Top surface (m).
  double thickness = 0.3;
  std::vector<OpeningSpec> openings;
};

/// A ground-truth world described by primitives (the YAML world format), or by a file.
struct WorldSpec {
  std::string name = "world";
  double resolution = 0.1;  ///< Voxel size of the ground truth (m).
  Aabb bounds;              ///< World box; the floor covers its xy extent.
  Pose2 start;              ///< Robot start (ground contact centre and heading).
  /// Height at or above the start's floor and below anything above it (YAML `start.probe_z`),
  /// to start on a platform or another storey; default floor height + 0.75 m for primitive worlds
  /// and the lowest standable surface of the start column for source files.
  std::optional<double> start_probe_z;
  double floor_height = 0.0;
  double floor_thickness = 0.2;
  TerrainSpec terrain;  ///< Slope and noise of the ground (flat by default).
  /// Ground truth from a file (.bt/.ot/.stl/.obj/.ply) instead of, or below, the primitives.
  std::string source_file;
  /// For octree files: what never-observed cells are (`source.unknown`: unobserved, occupied =
  /// kOpaque, or free). Unset = `auto`: unobserved for a scan's octree, free for a file without
  /// any free cell, such as ground_truth.bt. See world::UnknownCells.
  std::optional<UnknownCells> source_unknown;
  bool source_solid = false;  ///< For meshes: fill closed volumes.
  /// For octree files: the scan floor model (`source.floor`); see applyScanFloor.
  ScanFloorConfig source_floor;
  bool has_floor = true;
  std::vector<WallSpec> walls;
  std::vector<BoxSpec> boxes;
  std::vector<CylinderSpec> cylinders;
  std::vector<RailingSpec> railings;
  std::vector<ShrubSpec> shrubs;
  std::vector<StepSpec> steps;
  std::vector<DitchSpec> ditches;
  std::vector<RampSpec> ramps;
  std::vector<SlabSpec> slabs;

  /// Throws gg::ConfigError naming the element and field of every invalid value.
  void validate() const;
};

}  // namespace gg::world

#endif  // GG_WORLD_WORLD_SPEC_H_
