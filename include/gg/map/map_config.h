#ifndef GG_MAP_MAP_CONFIG_H_
#define GG_MAP_MAP_CONFIG_H_

namespace gg::map {

/// Parameters of the robot's occupancy map. Defaults are DSVP's OctoMap settings.
struct MapConfig {
  double resolution = 0.3;           ///< Voxel edge length (m).
  double prob_hit = 0.65;            ///< Occupancy probability update for an endpoint.
  double prob_miss = 0.4;            ///< Occupancy probability update for a traversed voxel.
  double clamp_min = 0.12;           ///< Lower clamping probability.
  double clamp_max = 0.97;           ///< Upper clamping probability.
  double occupancy_threshold = 0.7;  ///< A voxel at or above this probability is occupied.
  double max_range = 15.0;           ///< Scan insertion range (m); farther points carve free space.
  /// When true, a scan's misses never lower a voxel that is occupied (at or above the
  /// threshold); only setCells() clears it. OctoMap's own rule (false) lets the rays that pass
  /// between the rails of a railing clear the 0.3 m voxel the rails occupy a fifth of, so the
  /// robot's map loses the thin obstacle it has seen; in a static world with a noise-free
  /// sensor a hit means the voxel holds a surface, which is what the collision check needs.
  bool keep_occupied = false;
  /// Cell edge (m) of the terrain evidence (TerrainEvidence) recorded beside the voxels from
  /// each scan's exact rays, which StateClassifier reads to find the drops, steps and obstacles
  /// the voxels cannot show (a pit's rim inside a voxel, a 0.4 m platform that the voxels
  /// quantise to a 0.3 m step, a door jamb in a voxel the rays through the door made free); 0
  /// (DSVP's map, the default) records none.
  double terrain_resolution = 0.0;
  /// With terrain evidence: how far beyond the footprint (m) a cell with evidence of a drop makes
  /// the state a drop. The rays that prove a drop begin to pass below the floor some way beyond
  /// the rim (where the first ray over the rim falls below it), so the robot keeps this far off.
  double drop_clearance = 0.3;
  /// With terrain evidence: the voxel rules (ground search, FCL body collision, the robot's own
  /// footprint knowledge) check only the footprint's core, its radius less half a voxel, and the
  /// terrain evidence alone checks the rim at its finer cells (returns in the body's heights,
  /// drops, the exact height spread). A 0.3 m voxel that holds 0.1 m of door jamb blocks the
  /// whole voxel, so a 0.9 m door leaves 0.6 m of free voxels for a 0.6 m body; the returns
  /// leave it 0.7 m or more. DSVP checks its robot against points for the same reason. Needs
  /// terrain_resolution > 0; false (the default) checks the whole footprint against the voxels.
  bool exact_footprint = false;
  /// With terrain evidence: a cell passed over below the floor that holds no return within a
  /// step below it is the shadow of a step down, not a drop, where a cell within max_step /
  /// tan 15 degrees holds a return within a step below the floor and no higher than the pass
  /// (the step's lower side; docs/map-and-terrain.md). Needed on ramps of a voxelised world,
  /// whose treads' feet lie in their edges' shadows. false (the default) keeps every such cell a
  /// drop.
  bool step_shadows = false;

  /// Throws gg::ConfigError naming every invalid field.
  void validate() const;
  bool operator==(const MapConfig& o) const;
};

}  // namespace gg::map

#endif  // GG_MAP_MAP_CONFIG_H_
