#ifndef GG_EXPLORE_FRONTIERS_H_
#define GG_EXPLORE_FRONTIERS_H_

#include <cstdint>
#include <map>
#include <vector>

#include "gg/common/types.h"
#include "gg/map/occupancy_map.h"

namespace gg::explore {

/// DSVP's global frontiers (dual_state_frontier.cpp), the global stage's relocation targets
/// (the positive-gain candidates are its fallback): points of a lattice at sensor height that are
/// unknown in the robot's map, with a free and no occupied x/y neighbour voxel. They do not
/// depend on the deciding gain, so both methods relocate to the same kind of target.
///
/// Frontiers are kept by lattice cell and re-validated at every update; a frontier the global
/// stage gave up on is "cleaned", and frontiers within `clean_radius` of a cleaned one are
/// ignored from then on (DSVP's isCleanedFrontier).
class Frontiers {
 public:
  /// @param lattice spacing of the candidate lattice (DSVP indoor: 0.5 m; default 0.8 m).
  explicit Frontiers(double lattice = 0.8, double clean_radius = 3.0);

  /// Drops frontiers that are no longer frontiers and adds those in the x/y box of `half`
  /// around `center`, at height `sensor_z`; `iteration` stamps new ones.
  void update(const map::OccupancyMap& map, const Vec3& center, const Vec2& half, int iteration);
  /// Gives up on the frontiers within the clean radius of `p` (x/y), for good; returns how many
  /// known frontiers that removed.
  std::size_t clean(const Vec2& p);
  /// The clean radius (m).
  double cleanRadius() const { return clean_radius_; }

  struct Frontier {
    Vec3 position;
    int iteration;
  };
  /// The frontiers, newest first (ties: lattice order), cleaned ones excluded.
  std::vector<Frontier> list() const;
  std::size_t size() const { return frontiers_.size(); }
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
  bool nearCleaned(const Vec2& p) const;
  std::int64_t key(const Vec3& p) const;

  double lattice_;
  double clean_radius_;
  std::map<std::int64_t, Frontier> frontiers_;
  std::vector<Vec2> cleaned_;
};

}  // namespace gg::explore

#endif  // GG_EXPLORE_FRONTIERS_H_
