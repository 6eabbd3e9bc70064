#include "gg/explore/explorer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "explorer_impl.h"

#include "gg/explore/contact_sensing.h"
#include "gg/map/robot_footprint.h"

namespace gg::explore {

const char* toString(Stage s) {
  switch (s) {
    case Stage::kStartup:
      return "startup";
    case Stage::kLocal:
      return "local";
    case Stage::kGlobal:
      return "global";
    case Stage::kHome:
      return "home";
  }
  return "invalid";
}

const char* toString(Termination t) {
  switch (t) {
    case Termination::kNoCandidates:
      return "no_candidates";
    case Termination::kReturnedHome:
      return "returned_home";
    case Termination::kIterationCap:
      return "iteration_cap";
    case Termination::kSimTimeCap:
      return "sim_time_cap";
    case Termination::kStalled:
      return "stalled";
    case Termination::kDrivenWithoutGain:
      return "driven_without_gain";
    case Termination::kInterrupted:
      return "interrupted";
  }
  return "invalid";
}

const char* toString(Outcome o) {
  switch (o) {
    case Outcome::kLocalPlan:
      return "local_plan";
    case Outcome::kNoGain:
      return "no_gain";
    case Outcome::kInvalidStart:
      return "invalid_start";
    case Outcome::kGlobalPlan:
      return "global_plan";
    case Outcome::kFrontierPlan:
      return "frontier_plan";
    case Outcome::kNoCandidate:
      return "no_candidate";
    case Outcome::kFrontierApproach:
      return "frontier_approach";
    case Outcome::kReachPlan:
      return "reach_plan";
  }
  return "invalid";
}

map::RobotConfig planningRobot(const map::RobotConfig& robot, double motion_step, double margin) {
  // A motion is checked at samples motion_step apart, and between two samples the body can come
  // closer to a corner than at either: a disc of radius r passing a voxel corner that both
  // neighbouring samples clear by exactly r dips to sqrt(r^2 - (step/2)^2) from it, 1 cm into
  // it for r = 0.3 m and 0.15 m samples (default world: door jambs grazed this way). Every
  // point of the swept disc lies within sqrt(r^2 + (step/2)^2) of the nearest sample, so a
  // planning disc of that radius covers the sweep; a box grows by half a step on every side.
  map::RobotConfig out = robot;
  const double half = 0.5 * motion_step;
  out.radius = std::sqrt(robot.radius * robot.radius + half * half) + margin;
  out.length += 2.0 * (half + margin);
  out.width += 2.0 * (half + margin);
  return out;
}

Explorer::Impl::Impl(const world::GroundTruth& t, const ExploreConfig& c)
    : truth(t),
      config(c),
      graph(c.loop.merge_distance_m, c.loop.candidate_refresh_m),
      frontiers(c.loop.frontier_lattice_m, c.loop.clean_radius_m) {
  config.validate();
  floor = world::analyzeFloor(truth, config.robot);
  map = std::make_unique<map::OccupancyMap>(config.map,
                                            map::chooseFrameOrigin(truth.bounds(), config.map));
  const double motion_step = 0.5 * map->resolution();
  planning_robot = planningRobot(config.robot, motion_step, config.loop.planning_margin_m);
  classifier = std::make_shared<map::StateClassifier>(*map, planning_robot);
  classifier->setMotionStep(motion_step);
  lidar = std::make_unique<sensor::SimulatedLidar>(truth.grid(),
                                                   sensor::lidarConfigFor(truth, config.sensor));
  coverage = std::make_unique<CoverageMeter>(truth, floor, config.robot, *map);
  reach = std::make_unique<GraphReachMeter>(truth, floor, config.robot.sensor_height,
                                            config.robot.max_step + map->resolution());
  driver = std::make_unique<RobotDriver>(truth, config.robot, config.loop);
  planners::LocalStageConfig local_config;
  local_config.planner_params = config.planner_params;
  local_config.gain = config.gain;
  local_config.hull = config.hull;
  local_config.seed = config.seed;
  local_config.time_limit_s = config.loop.planner_time_limit_s;
  local_config.global_vch_memory = config.loop.global_vch_memory;
  local_bounds = truth.bounds();
  local_bounds.max.z() += config.robot.sensor_height;
  local = std::make_unique<planners::LocalStage>(*map, classifier, local_bounds, local_config);
  planners::ReachPlannerConfig reach_config;
  reach_config.max_attempts = config.loop.reach_attempts;
  reach_config.time_limit_s = config.loop.planner_time_limit_s;
  reach_planner =
      std::make_unique<planners::ReachPlanner>(classifier, local_bounds, reach_config, config.seed);
  pose.x = truth.start().x;
  pose.y = truth.start().y;
  pose.yaw = truth.start().yaw;
  pose.ground_z = floor.start_ground_z;
  updateSensor();
}

void Explorer::Impl::updateSensor() {
  sensor = map::standingSensorPosition(*map, config.robot, pose.x, pose.y, pose.ground_z);
}

gain::ExplorationRanker& Explorer::Impl::shadowRanker() {
  if (!shadow) {
    gain::GainConfig other = config.gain;
    other.method = config.gain.method == gain::GainMethod::kGraph ? gain::GainMethod::kUnknown
                                                                  : gain::GainMethod::kGraph;
    shadow = std::make_unique<gain::ExplorationRanker>(*map, other, config.hull);
  }
  return *shadow;
}

bool Explorer::Impl::sense(bool force) {
  using Clock = std::chrono::steady_clock;
  bool scanned = false;
  // The octree's inner nodes are refreshed once before the next plan (planningMap()), not
  // after every scan and step: a whole-tree pass per update dominated the loop's cost.
  while (force || t >= next_scan_t - 1e-9) {
    force = false;
    const auto t0 = Clock::now();
    lidar->scan(sensor, pose.yaw, scan, t);
    map->insertScan(scan.points, scan.origin, /*update_inner=*/false);
    if (!contacts.empty()) map->setCells(contacts, CellState::kOccupied, /*update_inner=*/false);
    scan_ms += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    next_scan_t += lidar->scanPeriod();
    scanned = true;
  }
  // The robot's wheels and body tell it about the floor it stands on at every step (after the
  // scan, which must not overwrite what the robot touches).
  // With the planner's body, so that the cells written are those the classifier examines for
  // the robot's own pose (insertRobotFootprint's contract): with the true body the start of
  // geb079 was invalid for the planner, its grown footprint meeting a ring of voxels whose
  // sensor-height slab no beam had reached.
  map::insertRobotFootprint(*map, planning_robot, sensor, /*update_inner=*/false);
  coverage->markDrivenOver(sensor);
  if (t >= next_coverage_t - 1e-9) {
    sampleCoverage();
    next_coverage_t += config.loop.coverage_period_s;
  }
  return scanned;
}

bool Explorer::Impl::obstacleAhead() {
  const std::vector<Vec3> ahead = driver->lookahead(pose.x, pose.y, config.loop.lookahead_m);
  if (ahead.empty()) return false;
  map->updateInner();  // FCL prunes its descent on inner nodes
  // The edge the robot is on is checked from its start, as the planner checked it: the same
  // samples, so on an unchanged map the check agrees with the plan. Checked from the robot's
  // position it samples other points, which can meet what lies between the planner's samples;
  // the robot then stopped, replanned the same edge from 0.1 m further, turned, and stopped again
  // until the watchdog fired (default world, Graph Gain seed 3, beside a planter).
  Vec3 from = sensor;
  double behind = 0.0;  // the part of the current edge already behind the robot
  if (const std::optional<Vec3> start = driver->edgeStart()) {
    // Only while the robot is on that edge: it drives onto every waypoint exactly except the
    // path's first, which it may skip within the tolerance and then drive a line of its own.
    const Vec2 a = start->head<2>(), d = ahead.front().head<2>() - a;
    const Vec2 r = sensor.head<2>() - a;
    const double length = d.norm();
    if (length > 1e-9 && std::abs(d.x() * r.y() - d.y() * r.x()) / length < 1e-6) {
      from = *start;
      behind = r.dot(d) / (length * length);
    }
  }
  for (const Vec3& to : ahead) {
    map::MotionResult m = classifier->classifyEdge(from, to, pose.yaw);
    if (m.state == map::StateClass::kOccupied && m.fraction <= behind) {
      // Blocked only behind the robot (the map changed there): what lies ahead is checked from
      // the robot itself.
      m = classifier->classifyEdge(sensor, to, pose.yaw);
      behind = 0.0;
    }
    // The robot's own pose is not judged: only what lies ahead of it can be avoided.
    if (m.state == map::StateClass::kOccupied && m.fraction > behind) return true;
    from = to;
    behind = 0.0;
  }
  return false;
}

bool Explorer::Impl::isScanHoleRefusal(const CollisionEvent& e) const {
  if (e.kind == world::RefusalKind::kUnobservedFloor) return true;
  return e.kind == world::RefusalKind::kDrop &&
         truth.scanHoleNear(e.to.x(), e.to.y(), config.robot.footprintRadius());
}

void Explorer::Impl::feelContact(const Vec2& at) {
  // The robot learns from touching: the ground-truth voxels its body would meet at the refused
  // position become occupied in its map, and the floor under it takes its true state (free
  // below the ground of a pit), so the planner stops choosing the same motion. Without it a
  // rail too thin for a LiDAR voxel, or a step in the blind zone, made the robot collide again
  // at every iteration, without simulated time advancing.
  const Contact contact =
      senseContact(truth.grid(), config.robot, pose.ground_z, map->resolution(), at);
  const std::vector<Vec3>& free = contact.free;
  std::vector<Vec3> occupied = contact.occupied;
  // A step refused again where one was refused before blocks the way ahead in the map. So does
  // a drop at once: the scans that follow hit the floor beside the edge inside the same 0.3 m
  // voxel and make it ground again, so the free cells alone did not keep the planner away
  // (default world, seed 2: the same drop refused twice within a second).
  const Vec2 here(pose.x, pose.y);
  const std::optional<Vec3> block =
      !free.empty() ? blockAhead(here, at, pose.ground_z, config.robot, map->resolution())
                    : repeatedRefusalBlock(refusals, here, at, pose.ground_z, config.robot,
                                           map->resolution());
  refusals.push_back(at);
  if (block) occupied.push_back(*block);
  map->setCells(free, CellState::kFree, /*update_inner=*/false);
  map->setCells(occupied, CellState::kOccupied, /*update_inner=*/false);
  // Each voxel once: the robot may press against the same rail many times. Cell centres of one
  // voxel are bit-identical, so sorting and dropping equal neighbours removes the repeats.
  contacts.insert(contacts.end(), occupied.begin(), occupied.end());
  const auto less = [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::sort(contacts.begin(), contacts.end(), less);
  contacts.erase(std::unique(contacts.begin(), contacts.end()), contacts.end());
}

void Explorer::Impl::sampleCoverage() {
  const Coverage c = coverage->measure(*map);
  CoverageSample s;
  s.t_s = t;
  s.observed = c.observedFraction();
  s.floor = c.floorFraction();
  s.explored_volume_m3 = c.explored_volume_m3;
  s.distance_m = result.distance_m;
  reach->update(graph.nodes());
  s.graph_reach = reach->fraction();
  if (c.storeys.size() > 1) {
    for (std::size_t k = 0; k < c.storeys.size(); ++k) {
      s.storey_observed.push_back(c.storeys[k].observedFraction());
      s.storey_graph_reach.push_back(reach->storeyFraction(static_cast<int>(k)));
    }
  }
  result.coverage_samples.push_back(std::move(s));
  result.coverage = c;
  if (s.observed > best_observed + config.loop.stall_min_gain) {
    best_observed = s.observed;
    last_gain_t = t;
  }
  if (s.observed > gainless_mark_observed + config.loop.gainless_min_gain) {
    gainless_mark_observed = s.observed;
    gainless_mark_m = result.distance_m;
    gainless_relocated = false;
  }
  if (!result.time_to_95_s && s.observed >= 0.95) result.time_to_95_s = t;
  if (!result.time_to_99_s && s.observed >= 0.99) result.time_to_99_s = t;
  if (!result.reach_time_to_95_s && s.graph_reach >= 0.95) result.reach_time_to_95_s = t;
  if (!result.reach_time_to_99_s && s.graph_reach >= 0.99) result.reach_time_to_99_s = t;
}

void Explorer::Impl::record(Stage stage) {
  TrajectorySample s;
  s.t_s = t;
  s.sensor = sensor;
  s.yaw = pose.yaw;
  s.stage = stage;
  result.trajectory.push_back(s);
}

std::optional<Termination> Explorer::Impl::shouldStop(int iterations) const {
  if (hooks->stop != nullptr && hooks->stop->load()) return Termination::kInterrupted;
  if (iterations >= config.loop.max_iterations) return Termination::kIterationCap;
  if (t >= config.loop.max_sim_time_s) return Termination::kSimTimeCap;
  if (t - last_gain_t >= config.loop.stall_time_s) return Termination::kStalled;
  if (gainless_relocated && drivenWithoutGain()) return Termination::kDrivenWithoutGain;
  return std::nullopt;
}

void Explorer::Impl::startup() {
  record(Stage::kStartup);
  sense(/*force=*/true);
  if (!config.loop.startup_turn) return;
  // A full turn in place at the turn-rate limit, scanning at the sensor's rate.
  const double dt = config.loop.control_dt_s;
  const double rate = config.loop.max_yaw_rate_dps * 3.14159265358979323846 / 180.0;
  const int steps = static_cast<int>(std::ceil(2.0 * 3.14159265358979323846 / (rate * dt)));
  const double step = 2.0 * 3.14159265358979323846 / steps;
  for (int i = 0; i < steps; ++i) {
    if (hooks->stop != nullptr && hooks->stop->load()) return;
    pose.yaw = wrapAngle(pose.yaw + step);
    t += dt;
    record(Stage::kStartup);
    sense(false);
  }
}

void Explorer::Impl::backOff(Stage stage) {
  // Back through the recorded positions (in reverse, keeping the heading), one control step
  // each: the trajectory holds one sample per control step.
  if (config.loop.backoff_m <= 0.0) return;
  // The last 200 s of samples are more than any way back needs.
  const std::size_t n = result.trajectory.size(), first = n > 4000 ? n - 4000 : 0;
  std::vector<Vec2> visited;
  visited.reserve(n - first);
  for (std::size_t i = first; i < n; ++i) visited.push_back(result.trajectory[i].sensor.head<2>());
  for (const Vec2& p : wayBack(visited, Vec2(pose.x, pose.y), config.loop.backoff_m)) {
    const double ground = driver->standableGround(p.x(), p.y(), pose.ground_z);
    if (!std::isfinite(ground)) return;
    const double d = (p - Vec2(pose.x, pose.y)).norm();
    pose.x = p.x();
    pose.y = p.y();
    pose.ground_z = ground;
    result.distance_m += d;
    t += config.loop.control_dt_s;
    updateSensor();
    record(stage);
    sense(false);
  }
}

Explorer::Impl::Drive Explorer::Impl::drive(Stage stage, double max_time_s) {
  const double dt = config.loop.control_dt_s;
  const double t_end = t + max_time_s;
  // A global path's edges were valid in the map of their time: what lies ahead is checked
  // before the first step too, not only after the next scan (four control steps later), or the
  // robot drove into what it had just touched, again and again.
  if ((stage == Stage::kGlobal || stage == Stage::kHome) && config.loop.lookahead_m > 0.0 &&
      obstacleAhead()) {
    ++result.obstacle_stops;
    return Drive::kObstacle;
  }
  while (driver->hasPath()) {
    if (hooks->stop != nullptr && hooks->stop->load()) return Drive::kStopped;
    if (t >= config.loop.max_sim_time_s) return Drive::kStopped;
    const Vec2 from(pose.x, pose.y);
    const StepResult r = driver->step(pose, dt, &result.distance_m);
    if (r == StepResult::kReached) break;
    t += dt;
    if (r == StepResult::kBlocked) {
      // The ground truth does not allow the step: a collision, reported and never hidden. The
      // robot stays where it is and the plan is abandoned. A refusal for a hole in a scan's
      // floor (unobserved floor, or a drop where the floor model left a hole) is the scan's
      // gap, not something the robot hit: it is counted apart under its own name.
      const Vec2 refused = driver->refusedAt();
      CollisionEvent event{t, from, refused, driver->refusal().text, driver->refusal().kind};
      if (isScanHoleRefusal(event)) {
        result.scan_hole_refusals.push_back(std::move(event));
      } else {
        result.collisions.push_back(std::move(event));
      }
      feelContact(refused);
      blocked_index = driver->nextIndex();
      driver->clearPath();
      record(stage);
      sense(false);
      backOff(stage);
      return Drive::kBlocked;
    }
    updateSensor();
    record(stage);
    if (sense(false) && config.loop.lookahead_m > 0.0 && obstacleAhead()) {
      ++result.obstacle_stops;
      return Drive::kObstacle;
    }
    if (t >= t_end - 1e-9) return driver->hasPath() ? Drive::kPeriod : Drive::kReached;
  }
  return Drive::kReached;
}

Explorer::Explorer(const world::GroundTruth& truth, const ExploreConfig& config)
    : impl_(std::make_unique<Impl>(truth, config)) {}

Explorer::~Explorer() = default;

const map::OccupancyMap& Explorer::map() const { return *impl_->map; }
const world::FloorAnalysis& Explorer::floor() const { return impl_->floor; }
const GlobalGraph& Explorer::globalGraph() const { return impl_->graph; }

double Explorer::graphReach(double radius) const {
  const Impl& s = *impl_;
  return explore::graphReach(s.truth, s.floor, s.graph.nodes(), s.config.robot.sensor_height,
                             s.config.robot.max_step + s.map->resolution(), radius);
}

}  // namespace gg::explore
