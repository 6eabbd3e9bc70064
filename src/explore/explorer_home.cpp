// The way home (LoopConfig::return_home): from the robot's storey along the global graph to the
// start, around what the map or the ground truth showed blocked on the way.
#include <algorithm>
#include <limits>
#include <vector>

#include "explorer_impl.h"

namespace gg::explore {

int Explorer::Impl::homeStart() {
  // A node of the robot's own deck (the 3-D nearest may lie on the deck below) that its map lets
  // it drive to in a straight line, nearest first within the link radius: the leg from the robot
  // to the path's first node is no graph edge, so a blocked one was never removed and every
  // attempt met it again (garage, Unknown Gain seed 2: 12 of 20 attempts stopped on such a leg, six
  // in a row on one).
  map->updateInner();  // FCL prunes its descent on inner nodes
  const int near = graph.nearestWithin(
      sensor, std::max(config.loop.link_radius_m, 2.0 * map->resolution()), layerGap(), [&](int i) {
        return classifier->classifyEdge(sensor, graph.nodes()[i], pose.yaw).state ==
               map::StateClass::kFree;
      });
  return near >= 0 ? near : graph.nearest(sensor, layerGap());
}

std::optional<Termination> Explorer::Impl::returnHome() {
  // Along the global graph to its first node, the start's root; a path the robot's map shows
  // blocked loses its blocked edges, and an edge the ground truth refused loses that edge, as a
  // relocation's do (afterRelocation); it is then planned again, a bounded number of times.
  for (int attempt = 0; attempt < 20; ++attempt) {
    const std::vector<int> home = graph.shortestPath(homeStart(), 0);
    if (home.empty()) break;
    std::vector<Vec3> waypoints;
    for (int n : home) waypoints.push_back(graph.nodes()[n]);
    driver->setPath(waypoints);
    const Drive d = drive(Stage::kHome, std::numeric_limits<double>::infinity());
    if (d == Drive::kStopped) return std::nullopt;
    if (d == Drive::kReached) {
      result.returned_home = true;
      return Termination::kReturnedHome;
    }
    if (d == Drive::kObstacle) dropBlockedEdges(home);
    if (d == Drive::kBlocked) {
      // A refusal beside a ramp's top on the way down from a deck ended the way home before.
      if (blocked_index < 1 || blocked_index >= home.size()) break;
      graph.removeEdge(home[blocked_index - 1], home[blocked_index]);
    }
  }
  // No way home on the graph: explored out all the same.
  return Termination::kNoCandidates;
}

}  // namespace gg::explore
