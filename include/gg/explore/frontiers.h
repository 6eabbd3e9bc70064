#ifndef GG_EXPLORE_FRONTIERS_H_
#define GG_EXPLORE_FRONTIERS_H_

#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "gg/common/types.h"
#include "gg/explore/floor_edges.h"
#include "gg/map/occupancy_map.h"

namespace gg::explore {

/// DSVP's global frontiers (dual_state_frontier.cpp), the global stage's relocation targets
/// (the positive-gain candidates are its fallback): points of a lattice at sensor height that are
/// unknown in the robot's map, with a free and no occupied x/y neighbour voxel. They do not
/// depend on the deciding gain, so both methods relocate to the same kind of target.
///
/// Frontiers are kept by lattice cell and re-validated at every update; a frontier the global
/// stage gave up on is "cleaned", and frontiers within `clean_radius` (x/y) of a cleaned one and
/// within kCleanDz of its height are ignored from then on (DSVP's isCleanedFrontier, per level:
/// giving up the ground floor under a deck gives up nothing on the deck).
///
/// Besides them it keeps the floor edges of the other levels (floor_edges.h, addFloorEdges()):
/// one per lattice cell and level, re-validated at every update too, cleaned the same way.
class Frontiers {
 public:
  /// @param lattice spacing of the candidate lattice (DSVP indoor: 0.5 m; default 0.8 m).
  explicit Frontiers(double lattice = 0.8, double clean_radius = 3.0);

  /// Drops frontiers that are no longer frontiers and adds those in the x/y box of `half`
  /// around `center`, at height `sensor_z`; `iteration` stamps new ones.
  void update(const map::OccupancyMap& map, const Vec3& center, const Vec2& half, int iteration);
  /// Adds the floor edges (findFloorEdges()) in the x/y box of `half` around `center` whose
  /// ground lies within `dz` of `ground` but off the robot's floor at `ground`, and where
  /// `stands(sensor position)` says the robot can stand (the loop asks its classifier: the top
  /// of a car's side or a wall is an edge of observed "floor" too); `iteration` stamps new ones.
  /// `shape` also re-validates them from then on.
  void addFloorEdges(const map::OccupancyMap& map, const Vec3& center, double ground,
                     const Vec2& half, double dz, const FloorEdgeShape& shape,
                     const std::function<bool(const Vec3&)>& stands, int iteration);
  /// Gives up on the frontiers (floor edges included) within the clean radius of `p` (x/y) and
  /// kCleanDz of its height, for good; returns how many known frontiers that removed.
  std::size_t clean(const Vec3& p);
  /// Height (m) within which a cleaned point gives up frontiers: a level, not a storey.
  static constexpr double kCleanDz = 1.0;
  /// The clean radius (m).
  double cleanRadius() const { return clean_radius_; }

  struct Frontier {
    Vec3 position;
    int iteration;
    bool floor_edge = false;  ///< A floor edge (floor_edges.h), not a sensor-height frontier.
  };
  /// The frontiers, newest first (ties: lattice order, the sensor-height ones before the floor
  /// edges), cleaned ones excluded.
  std::vector<Frontier> list() const;
  std::size_t size() const { return frontiers_.size() + floor_edges_.size(); }
  /// How many of them are floor edges.
  std::size_t floorEdges() const { return floor_edges_.size(); }
  /// How many other frontiers lie within `radius` (x/y) of `p` (DSVP keeps a global frontier
  /// only with company within 5 m: a lone one is a hole the LiDAR left in a wall or floor).
  std::size_t neighbours(const Vec2& p, double radius) const;
  /// The frontiers of list() grouped into clusters: two frontiers within `link` (x/y) of each
  /// other are in one. Each cluster lists indices into list(), ascending; clusters are ordered
  /// by their first index (so by their newest frontier).
  static std::vector<std::vector<int>> clusters(const std::vector<Frontier>& frontiers,
                                                double link);
  /// Whether the segment from `from` to the frontier `f` crosses no occupied voxel of `map`
  /// (DSVP's visibility test of a relocation target: a frontier behind a wall is another
  /// room's, or outside the building).
  static bool visible(const map::OccupancyMap& map, const Vec3& from, const Vec3& f);

 private:
  bool isFrontier(const map::OccupancyMap& map, const Vec3& p) const;
  // Within the clean radius (x/y) and kCleanDz of each other: what one clean gives up.
  bool withinClean(const Vec3& a, const Vec3& b) const;
  bool nearCleaned(const Vec3& p) const;
  std::int64_t key(const Vec3& p) const;
  // A floor edge's cell: its lattice cell and its level (ground height in metres, rounded).
  std::pair<std::int64_t, std::int64_t> edgeKey(const Vec3& p) const;

  double lattice_;
  double clean_radius_;
  std::map<std::int64_t, Frontier> frontiers_;
  std::map<std::pair<std::int64_t, std::int64_t>, Frontier> floor_edges_;
  FloorEdgeShape edge_shape_;
  std::vector<Vec3> cleaned_;
};

}  // namespace gg::explore

#endif  // GG_EXPLORE_FRONTIERS_H_
