// The exploration loop's stages: the run, a local iteration, a global relocation.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "explorer_impl.h"

#include "gg/explore/floor_edges.h"
#include "gg/explore/frontier_target.h"

namespace gg::explore {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The run's figures per storey. A trajectory sample stands on the storey world::storeyUnder gives.
std::vector<StoreyResult> storeyResults(const world::GroundTruth& truth,
                                        const world::FloorAnalysis& floor,
                                        const map::RobotConfig& robot, const ExploreResult& r,
                                        const GraphReachMeter& reach) {
  std::vector<StoreyResult> out(floor.storeys.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].mean_ground_z = floor.storeys[k].mean_ground;
    out[k].reachable_m2 = floor.storeys[k].area_m2;
    if (k < r.coverage.storeys.size()) {
      out[k].observed_coverage = r.coverage.storeys[k].observedFraction();
    }
    out[k].graph_reach = reach.storeyFraction(static_cast<int>(k));
  }
  for (const TrajectorySample& t : r.trajectory) {
    const int k = world::storeyUnder(truth, floor, t.sensor, robot.sensor_height);
    if (k >= 0) out[static_cast<std::size_t>(k)].visited = true;
  }
  return out;
}
}  // namespace

void Explorer::Impl::localIteration(IterationRecord& rec) {
  const auto t_inner = Clock::now();
  map->updateInner();  // FCL prunes its descent on inner nodes
  rec.wall.scan_ms += msSince(t_inner);
  const bool want_problem =
      hooks->wants_problem && hooks->problem && hooks->wants_problem(rec.iteration);
  planners::LocalPlanInputs inputs;
  const planners::LocalPlan plan = local->plan(sensor, want_problem ? &inputs : nullptr);
  if (plan.hit_time_limit) ++result.planner_time_limits;
  rec.hit_time_limit = plan.hit_time_limit;
  ++result.local_iterations;
  const ExplorationTree& tree = local->tree();
  const gain::RankingResult& ranking = local->ranking();
  rec.nodes = tree.nodes.size();
  rec.edges = tree.edges.size();
  for (const ExpansionFailure& f : tree.failures) {
    ++rec.failures[static_cast<int>(f.label)];
    if (f.parent < 0) ++rec.carried_vch;
  }
  rec.wall.tree_ms = std::max(0.0, plan.solve_ms - plan.rankings.total_ms);
  rec.wall.hull_ms = plan.rankings.hull_ms;
  rec.wall.gain_ms = plan.rankings.gain_ms + plan.rankings.score_ms;
  // A ranking that belongs to this tree (an invalid start leaves none).
  const bool ranked = !tree.nodes.empty() && ranking.volumetric_gain.size() == tree.nodes.size();
  if (ranked) rec.wall.final_gain_ms = ranking.timings.iterationGainMs();

  const auto t0 = Clock::now();
  if (!tree.nodes.empty()) {
    const std::vector<int> ids = graph.merge(tree);
    root_node = ids[tree.root];
    linkRoot(ids);
    if (ranked) graph.refreshCandidates(tree, ids, ranking.volumetric_gain, rec.iteration);
  }
  if (want_problem && !tree.nodes.empty()) {
    std::optional<Vec3> viewpoint;
    if (plan.status == planners::LocalPlan::Status::kViewpoint && !plan.path.empty()) {
      viewpoint = plan.path.back();
    }
    hooks->problem(ProblemView{rec, inputs, pose.yaw, local_bounds, viewpoint, *map});
  }
  if (plan.status == planners::LocalPlan::Status::kViewpoint) {
    rec.outcome = Outcome::kLocalPlan;
    rec.best_node = ranking.best;
    rec.best_gain_m3 = ranking.volumetric_gain[ranking.best];
    rec.best_score = ranking.best_score;
    driver->setPath(plan.path);
    local->adopt(plan.path);
  } else {
    rec.outcome = plan.status == planners::LocalPlan::Status::kInvalidStart ? Outcome::kInvalidStart
                                                                            : Outcome::kNoGain;
  }
  frontiers.update(*map, sensor, config.gain.window_half_extent_m.head<2>(), rec.iteration);
  rec.frontiers = frontiers.size();
  rec.wall.selection_ms = msSince(t0);

  // The other gain on the same tree: timed (shadow gain) and/or kept for a snapshot.
  const bool want_snapshot = hooks->wants_snapshot && hooks->wants_snapshot(rec.iteration);
  gain_scratch[0].clear();
  gain_scratch[1].clear();
  if (ranked && (config.shadow_gain || want_snapshot)) {
    gain::ExplorationRanker& other = shadowRanker();
    const auto& direction = local->ranker().explorationDirection();
    if (direction) {
      other.setExplorationDirection(*direction);
    } else {
      other.clearExplorationDirection();
    }
    const gain::RankingResult r = other.rank(tree);
    if (config.shadow_gain) rec.wall.shadow_gain_ms = r.timings.iterationGainMs();
    const bool graph_decides = config.gain.method == gain::GainMethod::kGraph;
    gain_scratch[graph_decides ? 0 : 1] = ranking.volumetric_gain;
    gain_scratch[graph_decides ? 1 : 0] = r.volumetric_gain;
  }
  if (want_snapshot && ranked && hooks->snapshot) snapshot(rec);
}

void Explorer::Impl::snapshot(const IterationRecord& rec) {
  const Vec3 half = config.gain.window_half_extent_m;
  const SnapshotView view{rec,
                          sensor,
                          pose.yaw,
                          local->tree(),
                          local->ranking(),
                          local->hull(),
                          local->ranker().frameOrigin(),
                          gain_scratch[0],
                          gain_scratch[1],
                          Aabb{sensor - half, sensor + half},
                          *map,
                          config.hull.storey_band_m};
  hooks->snapshot(view);
}

void Explorer::Impl::linkRoot(const std::vector<int>& ids) {
  if (config.loop.link_radius_m <= 0.0 || root_node < 0) return;
  in_local_graph.assign(graph.nodes().size(), 0);
  for (int id : ids) in_local_graph[id] = 1;
  const Vec3 root = graph.nodes()[root_node];
  map->updateInner();  // FCL prunes its descent on inner nodes
  // Nearest first: the search stops once the third link is made.
  int linked = 0;
  graph.nearestWithin(
      root, config.loop.link_radius_m, config.robot.max_step + 0.5 * map->resolution(), [&](int i) {
        if (in_local_graph[i]) return false;
        const map::MotionResult m = classifier->classifyEdge(root, graph.nodes()[i], pose.yaw);
        if (m.state != map::StateClass::kFree) return false;
        graph.link(root_node, i);
        return ++linked == 3;
      });
}

std::optional<std::pair<Candidate, std::vector<int>>> Explorer::Impl::frontierRelocation(
    int from, double min_distance) {
  const std::vector<Frontiers::Frontier> list = frontiers.list();
  FrontierTargetConfig c;
  c.link_m = 1.5 * config.loop.frontier_lattice_m;
  c.clean_radius_m = config.loop.clean_radius_m;
  c.reach_m = config.loop.frontier_reach_m;
  c.max_dz_m = config.robot.max_step + 0.5;
  const FrontierChoice choice = chooseFrontierTarget(
      graph, list, from, min_distance, c,
      [&](const Vec3& n, const Vec3& f) { return Frontiers::visible(*map, n, f); });
  for (const Vec3& p : choice.give_up) giveUpFrontier(p, "no_graph_node_within_reach");
  if (!choice.target) return std::nullopt;
  const Frontiers::Frontier& f = list[choice.target->frontier];
  relocation_frontier = f.position;
  return std::make_pair(Candidate{choice.target->node, f.iteration, 0.0},
                        graph.shortestPath(from, choice.target->node));
}

std::optional<Termination> Explorer::Impl::globalIteration(IterationRecord& rec, bool escape) {
  const auto t0 = Clock::now();
  // The local stage has just looked around the robot and found nothing worth driving to.
  graph.cleanCandidates(sensor.head<2>(), config.loop.clean_radius_m);
  if (config.loop.floor_frontiers) {
    // The other levels' frontiers in the window (floor_edges.h), or in the whole map
    // (LoopConfig::floor_frontiers_whole_map): only here, where the robot's own level has
    // nothing left nearby, as the column walks cost a scan's time.
    const map::RobotConfig& r = config.robot;
    const double ground = sensor.z() - r.sensor_height;
    Vec3 center = sensor, half = config.gain.window_half_extent_m;
    if (config.loop.floor_frontiers_whole_map) {
      const Aabb box = knownBox(*map);
      center = 0.5 * (box.min + box.max);
      half = 0.5 * (box.max - box.min);
      half.z() = std::max(box.max.z() - ground, ground - box.min.z());
    }
    map->updateInner();  // the classifier's FCL check prunes its descent on inner nodes
    frontiers.addFloorEdges(
        *map, center, ground, half.head<2>(), half.z(),
        {r.sensor_height, r.max_step, r.ground_clearance + r.body_height},
        [&](const Vec3& p) {
          return classifier->classify(p, pose.yaw).state == map::StateClass::kFree;
        },
        rec.iteration);
  }
  // Before the frontiers here are given up: one the local graph can see from a node the robot
  // has not driven to is approached first (LoopConfig::frontier_approach), at a watchdog escape
  // too (the frontier may be what the watchdog is waiting for).
  if (approachFrontier(rec)) return std::nullopt;
  // And a frontier here that the graph could not get to is planned for once before it goes.
  if (reachFrontiersHere(rec)) return std::nullopt;
  giveUpFrontier(sensor, "no_viewpoint_here", /*record_if_none=*/false);
  relocation_frontier.reset();
  const int from = root_node >= 0 ? root_node : graph.nearest(sensor, layerGap());
  // No frontier left anywhere and no coverage gain for a watchdog period: explored out. A
  // watchdog escape always meets the second condition (the watchdog fires on it, at this t); an
  // escape of the distance rule need not (a gain below its 0.2 % may be recent): it relocates,
  // and the rule ends the run when the robot drives as far again without gain.
  const bool explored_out = config.loop.end_without_frontiers && frontiers.size() == 0 &&
                            t - last_gain_t >= config.loop.progress_timeout_s;
  std::optional<std::pair<Candidate, std::vector<int>>> relocation;
  if (from >= 0 && escape && !explored_out) {
    // The watchdog fired: the local stage kept choosing viewpoints here whose gain the LiDAR
    // never realised (unknown pockets it cannot see into, or explored space outside the
    // current hull). Leave the window for the nearest frontier cluster beyond it, where the map
    // itself says something is unknown; else the most recent candidate beyond it.
    const double escape_m = config.gain.window_half_extent_m.head<2>().minCoeff();
    relocation = frontierRelocation(from, escape_m);
    if (relocation) {
      rec.outcome = Outcome::kFrontierPlan;
    } else {
      relocation = graph.relocation(from, escape_m);
      if (relocation) rec.outcome = Outcome::kGlobalPlan;
    }
  }
  if (!relocation && from >= 0 && !explored_out) {
    // DSVP relocates to global frontiers; the candidates (nodes of positive gain) are the
    // fallback when none is reachable.
    relocation = frontierRelocation(from, 0.0);
    if (relocation) {
      rec.outcome = Outcome::kFrontierPlan;
    } else {
      relocation = graph.relocation(from, config.loop.clean_radius_m);
      if (relocation) rec.outcome = Outcome::kGlobalPlan;
    }
  }
  rec.frontiers = frontiers.size();
  rec.wall.global_ms = msSince(t0);
  rec.nodes = graph.nodes().size();
  rec.edges = graph.edgeCount();
  if (!relocation) {
    rec.outcome = Outcome::kNoCandidate;
    if (!config.loop.return_home || from < 0) return Termination::kNoCandidates;
    return returnHome();
  }
  ++result.global_relocations;
  const Candidate target = relocation->first;
  rec.best_node = target.node;
  rec.best_gain_m3 = target.gain_m3;
  std::vector<Vec3> waypoints;
  for (int n : relocation->second) waypoints.push_back(graph.nodes()[n]);
  driver->setPath(waypoints);
  local->adopt(waypoints);
  const Drive d = drive(Stage::kGlobal, std::numeric_limits<double>::infinity());
  afterRelocation(d, target, relocation->second, rec);
  return std::nullopt;
}

void Explorer::Impl::afterRelocation(Drive d, const Candidate& target, const std::vector<int>& path,
                                     IterationRecord& rec) {
  const Vec2 goal = relocation_frontier ? Vec2(relocation_frontier->head<2>())
                                        : Vec2(graph.nodes()[target.node].head<2>());
  const AfterRelocation then = attempts.afterDrive(d, goal, relocation_frontier.has_value());
  if (then.remove_refused_edge && blocked_index >= 1 && blocked_index < path.size()) {
    graph.removeEdge(path[blocked_index - 1], path[blocked_index]);
  }
  if (then.drop_blocked_edges) dropBlockedEdges(path);
  if (then.give_up_candidate) graph.cleanCandidates(graph.nodes()[target.node].head<2>(), 0.1);
  if (then.give_up_frontier) {
    // Reached and still a frontier: the graph's nearest node does not see it, and the graph
    // may not reach one that does (a door no exploration node lined up with).
    if (d == Drive::kReached && relocation_frontier) {
      const Vec3 f = *relocation_frontier;
      const std::vector<Frontiers::Frontier> list = frontiers.list();
      const auto it = std::find_if(list.begin(), list.end(), [&](const Frontiers::Frontier& x) {
        return (x.position - f).norm() < 1e-6;
      });
      if (it != list.end() && reachFrontier(it->position, &rec)) return;
    }
    giveUpFrontier(*relocation_frontier, d == Drive::kReached   ? "not_seen_from_the_graph"
                                         : d == Drive::kBlocked ? "refused_by_ground_truth"
                                                                : "stopped_short_twice");
  }
}

void Explorer::Impl::dropBlockedEdges(const std::vector<int>& path) {
  // The global graph's edges were valid in the map of their time; the ones ahead that the map
  // now shows blocked are removed, so the next global path routes around them.
  map->updateInner();
  for (std::size_t i = std::max<std::size_t>(driver->nextIndex(), 1); i < path.size(); ++i) {
    const Vec3& a = graph.nodes()[path[i - 1]];
    const Vec3& b = graph.nodes()[path[i]];
    if (classifier->classifyEdge(a, b).state == map::StateClass::kOccupied) {
      graph.removeEdge(path[i - 1], path[i]);
    }
  }
  driver->clearPath();
}

void Explorer::Impl::finish(Termination why) {
  if (result.coverage_samples.empty() || result.coverage_samples.back().t_s < t) sampleCoverage();
  // The last global iteration may add nodes at the last sample's time: the final sample holds
  // the final graph's reach, so the series ends where metrics.json's graph_reach does.
  reach->update(graph.nodes());
  CoverageSample& last = result.coverage_samples.back();
  last.graph_reach = reach->fraction();
  if (!result.reach_time_to_95_s && last.graph_reach >= 0.95) result.reach_time_to_95_s = t;
  if (!result.reach_time_to_99_s && last.graph_reach >= 0.99) result.reach_time_to_99_s = t;
  result.termination = why;
  result.completed = why != Termination::kInterrupted;
  result.frontiers_left = frontiers.size();
  result.sim_time_s = t;
}

ExploreResult Explorer::run(const Hooks& hooks) {
  Impl& s = *impl_;
  const auto wall0 = Clock::now();
  s.hooks = &hooks;
  s.startup();
  Stage stage = Stage::kLocal;
  int iterations = 0;
  std::optional<Termination> end;
  // The watchdog measures progress since this time: from the end of the start-up, whose full
  // turn adds little to the first scan's 360-degree view (with a 3 s watchdog it fired before
  // the first local iteration, and the global stage, without a graph yet, ended the run).
  double watchdog_from = s.t;
  bool escape = false;  // the next global iteration was started by the watchdog
  while (!(end = s.shouldStop(iterations))) {
    const double timeout = s.config.loop.progress_timeout_s;
    if (stage == Stage::kLocal && !s.gainless_relocated && s.drivenWithoutGain()) {
      // Driven far without gain: leave for the global stage as the watchdog does, and count the
      // distance again from here; as far again without gain ends the run (shouldStop).
      stage = Stage::kGlobal;
      watchdog_from = s.t;
      escape = true;
      s.gainless_relocated = true;
      s.gainless_mark_m = s.result.distance_m;
      ++s.result.gainless_relocations;
    } else if (stage == Stage::kLocal && timeout > 0.0 &&
               s.t - std::max(s.last_gain_t, watchdog_from) >= timeout) {
      stage = Stage::kGlobal;
      watchdog_from = s.t;
      escape = true;
      ++s.result.watchdog_relocations;
    }
    IterationRecord rec;
    rec.iteration = iterations++;
    rec.t_s = s.t;
    rec.stage = stage;
    rec.wall.scan_ms = s.scan_ms;
    s.scan_ms = 0.0;
    bool drive_local = false;
    if (stage == Stage::kLocal) {
      s.localIteration(rec);
      if (rec.outcome == Outcome::kLocalPlan || rec.outcome == Outcome::kFrontierApproach) {
        s.no_gain_windows = 0;
        drive_local = true;
      } else if (++s.no_gain_windows >= s.config.loop.no_gain_windows) {
        stage = Stage::kGlobal;
      }
      s.result.iterations.push_back(rec);
    } else {
      s.result.iterations.push_back(rec);
      end = s.globalIteration(s.result.iterations.back(), escape);
      escape = false;
      watchdog_from = s.t;
      stage = Stage::kLocal;
      s.no_gain_windows = 0;
    }
    if (hooks.progress) {
      const double observed =
          s.result.coverage_samples.empty() ? 0.0 : s.result.coverage_samples.back().observed;
      hooks.progress(Progress{s.t, observed, rec.iteration, rec.stage});
    }
    if (end) break;
    if (drive_local &&
        s.drive(Stage::kLocal, s.config.loop.replan_period_s) != Impl::Drive::kPeriod) {
      s.driver->clearPath();
    }
  }
  // An exploration that stalled or drove without gain is explored out too (most garage runs end
  // so, every storey seen or not): with return_home the robot drives back from there as well.
  if (s.config.loop.return_home &&
      (*end == Termination::kStalled || *end == Termination::kDrivenWithoutGain)) {
    // The stall's reason stays the termination: returned_home (an exact solution in the
    // benchmark's numbering) says no candidate was left, which a stall does not.
    if (!s.returnHome()) {
      end = s.shouldStop(iterations);  // the cap or the caller's stop met on the way home
      if (!end) end = Termination::kSimTimeCap;
    }
  }
  s.finish(*end);
  s.map->updateInner();
  // finish() brought the meter up to the final graph: no second pass over the world.
  s.result.graph_reach = s.reach->fraction();
  s.result.storeys = storeyResults(s.truth, s.floor, s.config.robot, s.result, *s.reach);
  s.result.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  return s.result;
}

}  // namespace gg::explore
