#ifndef GG_EXPLORE_COVERAGE_METER_H_
#define GG_EXPLORE_COVERAGE_METER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gg/common/types.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_config.h"
#include "gg/world/ground_truth.h"
#include "gg/world/reachability.h"

namespace gg::explore {

/// Coverage of one storey (world::FloorAnalysis::storeys).
struct StoreyCoverage {
  double reachable_m2 = 0.0;
  double observed_m2 = 0.0;  ///< As Coverage::observed_m2, on this storey's floor.
  double observedFraction() const { return reachable_m2 > 0.0 ? observed_m2 / reachable_m2 : 0.0; }
};

/// Coverage of the robot's map against the ground truth's reachable floor, by area.
struct Coverage {
  double reachable_m2 = 0.0;  ///< The ground truth's reachable floor.
  /// Reachable floor whose map voxel at sensor height above the column's ground is known (free
  /// or occupied): the slab the planner treats as its frontier (the headline figure).
  double observed_m2 = 0.0;
  /// Reachable floor whose floor voxel is known or that the robot's footprint drove over (a
  /// VLP-16 at 0.75 m never sees the floor within 2.8 m of itself).
  double floor_m2 = 0.0;
  double explored_volume_m3 = 0.0;      ///< Known voxels inside the world bounds (CMU's figure).
  std::vector<StoreyCoverage> storeys;  ///< Per storey, in FloorAnalysis::storeys' order.

  double observedFraction() const { return reachable_m2 > 0.0 ? observed_m2 / reachable_m2 : 0.0; }
  double floorFraction() const { return reachable_m2 > 0.0 ? floor_m2 / reachable_m2 : 0.0; }
};

/// Measures Coverage for a ground truth and its floor analysis.
///
/// Every reachable ground-truth floor cell (a column on one storey) is weighted by its area; its
/// probes are the map voxels that hold (x, y, groundLevel(ground) + sensor_height) and (x, y,
/// groundLevel(ground) - res/2), with the map's quantised ground of ground_level.h. Cells of one
/// storey that share a map voxel are grouped at construction, so measure() makes one octree
/// query per distinct voxel and storey and allocates nothing once warm but the per-storey list.
///
/// Successive measures of the same map revisit only what changed: the probes and the known
/// volume are kept per x/y tile of the map (OccupancyMap::kTileShift), and measure() re-queries
/// the unknown probes and recomputes the volume of the tiles in which the map reports a voxel
/// whose state changed since the last measure (OccupancyMap::changedTiles); a known voxel stays
/// known until the map's forgetRevision() changes (then every tile is measured again). The explored
/// volume is the sum of the tiles' volumes, each leaf clipped to its tile and the world bounds, so
/// it equals knownVolume(bounds) up to the order of the floating-point additions. The map's frame
/// and resolution are fixed by the map given to the constructor.
class CoverageMeter {
 public:
  /// @param[in] map the robot's map (its frame and resolution); measure() takes the map again.
  CoverageMeter(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                const map::RobotConfig& robot, const map::OccupancyMap& map);

  /// Records that the robot's footprint stood at this sensor position (floor coverage): the
  /// cells under it on the ground it stood on.
  void markDrivenOver(const Vec3& sensor_position);
  /// Coverage of `map`, which must have the frame and resolution given at construction.
  Coverage measure(const map::OccupancyMap& map) const;

 private:
  struct Probe {
    Vec3 point;           // world coordinates of a map voxel centre
    std::size_t columns;  // reachable cells whose probe this is
    int storey;           // their storey
  };
  // An x/y tile of the map: its probes (ranges of tile_sensor_ and tile_floor_) and its part
  // of the world bounds (empty when it lies outside them).
  struct Tile {
    std::uint32_t key = 0;  // OccupancyMap::packTile
    Aabb box;
    bool in_bounds = false;
    std::uint32_t sensor_begin = 0, sensor_end = 0;
    std::uint32_t floor_begin = 0, floor_end = 0;
  };
  void measureTile(const map::OccupancyMap& map, std::size_t tile) const;

  std::vector<Probe> sensor_probes_;
  std::vector<Vec3> floor_probes_;            // world coordinates of floor voxel centres
  std::vector<std::uint32_t> floor_probe_;    // per reachable cell: its floor probe
  std::vector<std::uint8_t> driven_;          // per reachable cell: driven over
  std::vector<std::int32_t> column_first_;    // per ground-truth column: its first cell or -1
  std::vector<std::int32_t> next_in_column_;  // per cell: the next cell of its column or -1
  std::vector<double> cell_ground_;           // per cell: its ground
  std::vector<double> storey_reachable_m2_;   // per storey
  std::vector<Tile> tiles_;                   // ascending key
  std::vector<std::uint32_t> tile_sensor_;    // sensor probe indices, grouped by tile
  std::vector<std::uint32_t> tile_floor_;     // floor probe indices, grouped by tile
  // Probes known at the last measure(); a known voxel stays known until the map's
  // forgetRevision() changes, so measure() queries only the others.
  mutable std::vector<std::uint8_t> sensor_known_;  // per sensor probe
  mutable std::vector<std::uint8_t> floor_known_;   // per floor probe
  mutable std::vector<double> tile_known_m3_;       // per tile: known volume at the last measure
  mutable std::vector<std::uint32_t> changed_;      // scratch: tiles written since then
  mutable std::size_t observed_columns_ = 0;        // cells of the known sensor probes
  mutable std::vector<std::size_t> observed_per_storey_;
  mutable std::uint64_t forget_revision_ = 0;
  mutable std::uint64_t revision_ = 0;                   // the map's revision at the last measure
  mutable const map::OccupancyMap* measured_ = nullptr;  // the map of the last measure()
  const world::DenseGrid* grid_ = nullptr;
  double column_area_m2_ = 0.0;
  double footprint_radius_ = 0.0;
  double sensor_height_ = 0.0;
  double layer_gap_ = 0.0;  // world::FloorAnalysis::layer_gap
  Aabb bounds_;
};

/// Graph reach: the fraction of the reachable floor whose column centre lies within `radius`
/// (x/y) of a graph node standing on the same ground, i.e. whose ground is within `step` of the
/// node's height minus `sensor_height` (nodes are sensor positions). 0 without reachable floor.
double graphReach(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                  const std::vector<Vec3>& nodes, double sensor_height, double step,
                  double radius = 1.0);

}  // namespace gg::explore

#endif  // GG_EXPLORE_COVERAGE_METER_H_
