// Explorer::Impl: what the global stage tries at a frontier before it gives the frontier up
// (the frontier approach, the reach plan), and the giving up itself.
#include <algorithm>
#include <cmath>
#include <limits>

#include "explorer_impl.h"

namespace gg::explore {

bool Explorer::Impl::approachFrontier(IterationRecord& rec) {
  if (!config.loop.frontier_approach) return false;
  // The local graph of the last local iteration, rooted where the robot stands (or, after a
  // watchdog escape, near it); its shortest paths are the ones the ranker scored.
  const ExplorationTree& tree = local->tree();
  if (tree.nodes.empty() || tree.path_predecessor.size() != tree.nodes.size()) return false;
  // A watchdog escape comes after a drive: the robot may stand up to a step or two from the
  // root; it drives to the root first (the look-ahead checks that leg as any other).
  if ((tree.nodes[tree.root].position - sensor).head<2>().norm() > map->resolution()) return false;
  const double r2 = frontiers.cleanRadius() * frontiers.cleanRadius();
  map->updateInner();
  int best = -1;
  Vec3 target = Vec3::Zero();
  for (const Frontiers::Frontier& f : frontiers.list()) {
    if ((f.position - sensor).head<2>().squaredNorm() > r2) continue;
    const bool approached =
        std::any_of(approached_frontiers.begin(), approached_frontiers.end(),
                    [&](const Vec3& a) { return (a - f.position).norm() < 1e-6; });
    if (approached || Frontiers::visible(*map, sensor, f.position)) continue;
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
      if (static_cast<int>(i) == tree.root || tree.path_predecessor[i] < 0) continue;
      if (best >= 0 && tree.nodes[i].cost_from_root >= tree.nodes[best].cost_from_root) continue;
      if (Frontiers::visible(*map, tree.nodes[i].position, f.position)) {
        best = static_cast<int>(i);
        target = f.position;
      }
    }
  }
  if (best < 0) return false;
  approached_frontiers.push_back(target);
  std::vector<Vec3> path;
  for (int v = best; v >= 0; v = tree.path_predecessor[v]) path.push_back(tree.nodes[v].position);
  std::reverse(path.begin(), path.end());
  rec.outcome = Outcome::kFrontierApproach;
  rec.frontiers = frontiers.size();
  rec.best_node = best;
  driver->setPath(path);
  local->adopt(path);
  drive(Stage::kGlobal, std::numeric_limits<double>::infinity());
  return true;
}

bool Explorer::Impl::reachFrontier(const Vec3& f, IterationRecord* rec) {
  if (!config.loop.reach_plan) return false;
  const double radius = config.loop.reach_radius_m;
  const auto tried = [&](const Vec3& p) {
    return std::any_of(reach_tried.begin(), reach_tried.end(), [&](const Vec3& q) {
      return (q - p).head<2>().norm() <= radius && std::abs(q.z() - p.z()) <= Frontiers::kCleanDz;
    });
  };
  // A frontier the robot already stands by is one that no position near it shows: planning a
  // way there would drive nowhere.
  if ((f - sensor).head<2>().norm() <= radius + map->resolution() || tried(f)) return false;
  reach_tried.push_back(f);
  map->updateInner();  // FCL prunes its descent on inner nodes
  ++result.reach_plans;
  const planners::ReachPlan plan =
      reach_planner->plan(sensor, f, radius, config.robot.max_step + 0.5);
  if (plan.hit_time_limit) ++result.planner_time_limits;
  if (plan.status != planners::ReachPlan::Status::kReached || plan.path.size() < 2) return false;
  ++result.reach_plans_found;
  // The way joins the global graph (its motions were validated like the local graph's), so
  // later relocations and the way home can use the gap it found.
  ExplorationTree way;
  for (std::size_t i = 0; i < plan.path.size(); ++i) {
    way.nodes.push_back({plan.path[i], static_cast<int>(i) - 1, 0.0});
  }
  const std::vector<int> ids = graph.merge(way);
  // Its start is where the robot stands, which after a relocation need not be the last local
  // graph's root: it is joined to the nearest other node it has a free motion to, as linkRoot
  // joins a local graph's root.
  if (config.loop.link_radius_m > 0.0) {
    const int near = graph.nearestWithin(
        plan.path.front(), config.loop.link_radius_m,
        config.robot.max_step + 0.5 * map->resolution(), [&](int i) {
          return std::find(ids.begin(), ids.end(), i) == ids.end() &&
                 classifier->classifyEdge(graph.nodes()[i], plan.path.front(), pose.yaw).state ==
                     map::StateClass::kFree;
        });
    if (near >= 0) graph.link(near, ids.front());
  }
  if (rec != nullptr) {
    rec->outcome = Outcome::kReachPlan;
    rec->frontiers = frontiers.size();
    rec->best_node = ids.back();
    rec->nodes = graph.nodes().size();
    rec->edges = graph.edgeCount();
  }
  driver->setPath(plan.path);
  local->adopt(plan.path);
  const Drive d = drive(Stage::kGlobal, std::numeric_limits<double>::infinity());
  // A way that the ground truth or the updated map then shows blocked loses the blocked edges,
  // as a global path does (afterRelocation), so that no later path takes them again.
  if (d == Drive::kBlocked && blocked_index >= 1 && blocked_index < ids.size()) {
    graph.removeEdge(ids[blocked_index - 1], ids[blocked_index]);
  } else if (d == Drive::kObstacle) {
    dropBlockedEdges(ids);
  }
  return true;
}

bool Explorer::Impl::reachFrontiersHere(IterationRecord& rec) {
  if (!config.loop.reach_plan) return false;
  std::vector<Frontiers::Frontier> here;
  const double r = frontiers.cleanRadius();
  for (const Frontiers::Frontier& f : frontiers.list()) {
    if ((f.position - sensor).head<2>().norm() <= r) here.push_back(f);
  }
  // One plan per cluster, for its member nearest to the robot (ties: list order), nearest
  // cluster first.
  std::vector<Vec3> targets;
  for (const std::vector<int>& cluster :
       Frontiers::clusters(here, 1.5 * config.loop.frontier_lattice_m)) {
    int best = cluster.front();
    for (int i : cluster) {
      if ((here[i].position - sensor).head<2>().squaredNorm() <
          (here[best].position - sensor).head<2>().squaredNorm()) {
        best = i;
      }
    }
    targets.push_back(here[best].position);
  }
  std::stable_sort(targets.begin(), targets.end(), [&](const Vec3& a, const Vec3& b) {
    return (a - sensor).head<2>().squaredNorm() < (b - sensor).head<2>().squaredNorm();
  });
  for (const Vec3& f : targets) {
    if (reachFrontier(f, &rec)) return true;
  }
  return false;
}

void Explorer::Impl::giveUpFrontier(const Vec3& at, const char* reason, bool record_if_none) {
  const std::size_t removed = frontiers.clean(at);
  if (removed == 0 && !record_if_none) return;
  result.given_up_frontiers.push_back({t, at.head<2>(), removed, reason});
}

}  // namespace gg::explore
