#ifndef GG_PLANNERS_LOCAL_STAGE_H_
#define GG_PLANNERS_LOCAL_STAGE_H_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"
#include "gg/gain/exploration_ranker.h"
#include "gg/gain/gain_config.h"
#include "gg/hull/hull_config.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_config.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/support/vch_memory.h"
#include "gg/planners/support/vch_pruning.h"

namespace gg::planners {

/// Settings of the local stage: ExplorationRRG's parameters (declareParam names) and the gain.
struct LocalStageConfig {
  /// Planner parameters, handed to setParams(). The sliding window is the gain's
  /// (window_half_extent_m x, y); window keys given here must equal it.
  std::map<std::string, std::string> planner_params;
  gain::GainConfig gain;
  hull::HullConfig hull;
  unsigned seed = 1;  ///< The planner's sampling seed (one stream over the whole exploration).
  /// Safety limit of one solve() (wall clock). The planner stops on its own node budget and
  /// saturation rules long before it in practice; hitting it makes a run non-deterministic, so
  /// LocalPlan reports it.
  double time_limit_s = 30.0;
  /// Keep an exploration-wide V_ch memory (VchMemory) and add its points near the window to
  /// each solve's carried V_ch, as the official Graph Gain code does with the global graph's
  /// vertices. False: the paper's V_ch, the window's graph and failures plus what the pruning
  /// rule carries from the previous window.
  bool global_vch_memory = false;
};

/// Checks planner parameters (declareParam names, as YAML gives them) against ExplorationRRG:
/// every key must be one of its parameters and every value acceptable to its setter, so that a
/// config file fails when it is read, not when a run builds its planner. `mode`, if given,
/// must be `exploration`: the local stage always explores.
/// @throws gg::ConfigError naming `planner.<key>` and the problem.
void validatePlannerParams(const std::map<std::string, std::string>& params);

/// Every declared parameter of an ExplorationRRG (declareParam names) with its value after
/// `params` (checked as validatePlannerParams() does) have been set: the planner section of an
/// effective configuration, as `graphgain explore --print-config` prints it.
/// @throws gg::ConfigError as validatePlannerParams().
std::map<std::string, std::string> effectivePlannerParams(
    const std::map<std::string, std::string>& params);

/// The outcome of one local planning iteration.
struct LocalPlan {
  enum class Status {
    kViewpoint,     ///< A node with a positive score: drive along `path`.
    kNoGain,        ///< The graph holds no node with a positive score.
    kInvalidStart,  ///< The robot's own state is not free in its map.
  };
  Status status = Status::kNoGain;
  std::vector<Vec3> path;  ///< Sensor positions root -> best node (kViewpoint only).
  bool hit_time_limit = false;
  double solve_ms = 0.0;  ///< Wall time of solve(), rankings included.
  /// Sums over every ranking the planner made during solve() (its early stop ranks the graph
  /// once per new node from min_new_nodes_with_gain on), and their number.
  gain::RankingTimings rankings;
  int ranking_calls = 0;
};

/// What one plan() started from, enough to pose the same planning problem again (the problems
/// of `graphgain bench planner`): the seeds and the carried V_ch before solve() filtered them,
/// and the exploration direction the ranking used.
struct LocalPlanInputs {
  Vec3 sensor = Vec3::Zero();
  std::vector<Vec3> seeds;
  std::vector<VchPoint> carried_vch;
  std::optional<Vec2> exploration_direction;
};

/// DSVP's local stage on graphgain's planner, for a loop that owns the map: ExplorationRRG with
/// the gain module's ranker over a 3-D state space covering `bounds`, re-rooted at the robot at
/// every plan() with the previous graph as seeds and the previous V_ch carried over (the
/// paper's pruning rule, ExplorationRRG::carryOver()). The OMPL objects are hidden so that the
/// exploration loop compiles without OMPL.
class LocalStage {
 public:
  /// @param[in] map the robot's map; it and the classifier must outlive the stage.
  /// @param[in] bounds the state space's bounds (the world's, sensor heights included).
  /// @throws gg::ConfigError on an unknown or malformed planner parameter or an invalid config.
  LocalStage(const map::OccupancyMap& map, std::shared_ptr<map::StateClassifier> classifier,
             const Aabb& bounds, const LocalStageConfig& config);
  ~LocalStage();
  LocalStage(const LocalStage&) = delete;
  LocalStage& operator=(const LocalStage&) = delete;

  /// One iteration from the robot's sensor position: carry the previous graph over, solve.
  /// With `inputs`, what the solve starts from is copied there first.
  LocalPlan plan(const Vec3& sensor_position, LocalPlanInputs* inputs = nullptr);
  /// Adopts a plan's path: DSVP's exploration direction for the next rankings.
  void adopt(const std::vector<Vec3>& path);

  /// The graph and failure records of the last plan() (V_ch: nodes plus failures; carried
  /// points have parent -1).
  const ExplorationTree& tree() const;
  /// The final ranking of the last plan() (volumetric gains, best node, hull size, timings).
  const gain::RankingResult& ranking() const;
  /// The hull of the last ranking in the map frame (add ranker().frameOrigin() for world
  /// coordinates; empty for Unknown Gain).
  const hull::LabeledPolygon& hull() const;
  /// The ranker (its exploration direction is what a shadow ranker should copy).
  const gain::ExplorationRanker& ranker() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_LOCAL_STAGE_H_
