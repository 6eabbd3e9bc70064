#ifndef GG_BENCH_PLANNER_PROBLEM_H_
#define GG_BENCH_PLANNER_PROBLEM_H_

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"

namespace gg::bench {

/// One local planning problem of an exploration, as `graphgain explore --save-snapshots`
/// writes it (a folder with `problem.yaml` and the robot's map as `map.bt`) and
/// `graphgain bench planner` reads it: the map the planner saw, the robot's pose, the previous
/// graph (seeds) and V_ch it started from, the sliding window, and the viewpoint the deciding
/// gain chose there (the goal of the stock OMPL planners).
struct PlannerProblem {
  std::string world;              ///< The ground truth's name.
  std::string config_file;        ///< The exploration config, as given to graphgain explore.
  std::uint64_t config_hash = 0;  ///< FNV-1a of that file's bytes (it holds the settings).
  /// `graphgain explore --set` overrides of that file (a campaign's sweep), in order.
  std::vector<std::pair<std::string, std::string>> settings;
  std::string method;          ///< The deciding gain of the run ("graph" | "unknown").
  unsigned seed = 1;           ///< The run's seed.
  int iteration = 0;           ///< The loop iteration.
  double sim_time_s = 0.0;     ///< Simulated time of the iteration.
  Vec3 sensor = Vec3::Zero();  ///< The robot's sensor position (the root).
  double yaw = 0.0;
  double ground_z = 0.0;  ///< The ground under the robot (sensor height below the sensor).
  Aabb bounds;            ///< The state space the exploration planned in.
  Vec3 window_half = Vec3::Zero();            ///< The sliding window's half extent.
  Vec3 frame_origin = Vec3::Zero();           ///< The map frame's origin (map.bt is in that frame).
  double resolution = 0.0;                    ///< The map's resolution.
  std::vector<Vec3> seeds;                    ///< The previous graph's nodes.
  std::vector<VchPoint> carried_vch;          ///< The previous V_ch, before pruning.
  std::optional<Vec2> exploration_direction;  ///< DSVP's direction term of the ranking.
  std::optional<Vec3> viewpoint;    ///< The deciding gain's choice; none when it found none.
  std::string map_file = "map.bt";  ///< Relative to the problem's folder.

  /// The experiment name, unique over a campaign's runs and without spaces (Planner Arena
  /// keeps only a name's last word): `<world>_<method>_s<seed>_it<iteration>`.
  std::string name() const;
  /// Throws ConfigError naming the field when a value is not finite or out of range.
  void validate() const;
};

/// The problem.yaml text of a problem (numbers with 17 significant digits, so that a problem
/// read back is the same problem).
std::string plannerProblemYaml(const PlannerProblem& problem);

}  // namespace gg::bench

#endif  // GG_BENCH_PLANNER_PROBLEM_H_
