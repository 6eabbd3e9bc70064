#ifndef GG_PLANNERS_REACH_PLANNER_H_
#define GG_PLANNERS_REACH_PLANNER_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "gg/common/types.h"
#include "gg/map/state_classifier.h"

namespace gg::planners {

/// Settings of ReachPlanner.
struct ReachPlannerConfig {
  /// Extension attempts of one plan() (the planner's iterations): the bound that keeps a plan
  /// deterministic, unlike a time limit.
  int max_attempts = 4000;
  /// The sampling box: the x/y box of the start and the target grown by this (m, > 0).
  double margin_m = 2.0;
  double max_extension_m = 1.0;  ///< The planner's range (m).
  double goal_bias = 0.1;        ///< Share of samples drawn from the goal disc.
  /// Safety limit of one plan() (wall clock, s); hitting it makes a run non-deterministic, so
  /// ReachPlan reports it.
  double time_limit_s = 10.0;

  /// @throws gg::ConfigError naming the setting and the problem.
  void validate() const;
};

/// The outcome of one ReachPlanner::plan().
struct ReachPlan {
  enum class Status {
    kReached,       ///< `path` ends within the goal disc.
    kNotFound,      ///< The attempts ran out first.
    kInvalidStart,  ///< The start is not free in the robot's map.
  };
  Status status = Status::kNotFound;
  /// Sensor positions from the start to the end state, each at its own ground (kReached only),
  /// shortened greedily: each waypoint is the farthest later one that a free motion reaches.
  std::vector<Vec3> path;
  int attempts = 0;  ///< Extension attempts made.
  bool hit_time_limit = false;
  double solve_ms = 0.0;  ///< Wall time of the plan, the shortening included.
};

/// A goal-directed plan on the robot's map from a sensor position to a disc around a target:
/// graphgain's ExplorationRRG in goal mode (RRT growth with the planner's k-nearest RRG
/// connections; no minimum extension or vertex spacing, unlike the exploration graph), on the
/// classifier the exploration graph uses, in a box around both ends. It is what lets the
/// global stage extend its graph through a gap that the exploration graph's 0.8 m node spacing
/// does not place a node in (a 0.9 m door leaves the body's centre about 0.25 m of play; issue
/// 22, decision 0016). The OMPL objects are hidden so that the exploration loop compiles
/// without OMPL.
class ReachPlanner {
 public:
  /// @param classifier the robot's classifier (it and its map must outlive the planner).
  /// @param bounds the world's bounds (sensor heights included); the box is clipped to them.
  /// @throws gg::ConfigError when `config` is invalid.
  ReachPlanner(std::shared_ptr<const map::StateClassifier> classifier, const Aabb& bounds,
               const ReachPlannerConfig& config, std::uint32_t seed);

  /// Plans from the sensor position `from` to any free state whose x/y position lies within
  /// `radius` of `target` and whose sensor height, at its own ground, is within `max_dz` of the
  /// target's. Each call draws its samples and goal samples from streams seeded by the seed and
  /// the call's number, so a sequence of calls is reproducible.
  ReachPlan plan(const Vec3& from, const Vec3& target, double radius, double max_dz);

 private:
  std::shared_ptr<const map::StateClassifier> classifier_;
  Aabb bounds_;
  ReachPlannerConfig config_;
  std::uint32_t seed_;
  std::uint32_t calls_ = 0;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_REACH_PLANNER_H_
