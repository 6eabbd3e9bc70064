// The global stage's target choice on hand-made global graphs and frontier sets: the frontier
// relocation (chooseFrontierTarget) and what a relocation drive's end teaches
// (RelocationAttempts), which otherwise only whole explorations reach.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gg/explore/frontier_target.h"
#include "gg/explore/global_graph.h"
#include "gg/explore/relocation_attempts.h"

namespace gg::explore {
namespace {

constexpr double kZ = 0.75;  // sensor height: nodes and frontiers on one storey

// A graph of the given nodes (x, y at kZ) and edges.
GlobalGraph graphOf(const std::vector<Vec2>& points,
                    const std::vector<std::pair<int, int>>& edges) {
  GlobalGraph g(0.05, 1.0);
  ExplorationTree t;
  for (const Vec2& p : points) {
    TreeNode n;
    n.position = Vec3(p.x(), p.y(), kZ);
    t.nodes.push_back(n);  // parent -1: no edge
  }
  const std::vector<int> ids = g.merge(t);
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(ids[i], static_cast<int>(i));
  for (const auto& [a, b] : edges) g.link(a, b);
  return g;
}

// The robot at node 0 (0, 0) on a corridor: east 1 (2, 0), 2 (4, 0), 3 (6, 0), 4 (8, 0); west
// 5 (-2, 0), 6 (-4, 0), 7 (-6, 0); path cost = |x|. Node 8 (-4, 6) is an island.
GlobalGraph corridor() {
  return graphOf({{0, 0}, {2, 0}, {4, 0}, {6, 0}, {8, 0}, {-2, 0}, {-4, 0}, {-6, 0}, {-4, 6}},
                 {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 5}, {5, 6}, {6, 7}});
}

// Appends a cluster of `n` frontiers 0.8 m apart in y from (x, y) (one cluster at a 1.2 m link).
void addCluster(std::vector<Frontiers::Frontier>& f, double x, double y, int n, int iteration = 0) {
  for (int i = 0; i < n; ++i) f.push_back(Frontiers::Frontier{Vec3(x, y + 0.8 * i, kZ), iteration});
}

FrontierTargetConfig config() {
  FrontierTargetConfig c;
  c.link_m = 1.2;
  c.clean_radius_m = 3.0;
  c.reach_m = 20.0;
  c.max_dz_m = 0.65;
  return c;
}

const FrontierVisibility kSeesAll = [](const Vec3&, const Vec3&) { return true; };

TEST(FrontierTarget, TheClusterNearestAlongTheGraphWinsNotTheFirstListed) {
  const GlobalGraph g = corridor();
  std::vector<Frontiers::Frontier> f;
  addCluster(f, 8.5, 0.0, 3);   // 0-2: at node 4, cost 8
  addCluster(f, -4.5, 0.0, 3);  // 3-5: at node 6, cost 4
  const FrontierChoice c = chooseFrontierTarget(g, f, 0, 0.0, config(), kSeesAll);
  ASSERT_TRUE(c.target.has_value());
  EXPECT_EQ(c.target->node, 6);
  EXPECT_EQ(c.target->frontier, 3);  // the cluster's frontier x/y-nearest to the robot
  EXPECT_TRUE(c.give_up.empty());
}

TEST(FrontierTarget, TheRepresentativeIsTheClustersFrontierNearestTheRobot) {
  const GlobalGraph g = corridor();
  std::vector<Frontiers::Frontier> f;
  // Listed far end first: (8.5, 1.6) is farthest, (8.5, 0) nearest the robot.
  for (double y : {1.6, 0.8, 0.0}) f.push_back(Frontiers::Frontier{Vec3(8.5, y, kZ), 0});
  const FrontierChoice c = chooseFrontierTarget(g, f, 0, 0.0, config(), kSeesAll);
  ASSERT_TRUE(c.target.has_value());
  EXPECT_EQ(c.target->frontier, 2);
  EXPECT_EQ(c.target->node, 4);
}

TEST(FrontierTarget, AnUnreachableClusterIsSkippedAndNotGivenUp) {
  const GlobalGraph g = corridor();
  std::vector<Frontiers::Frontier> f;
  addCluster(f, -4.0, 6.5, 3);  // at the island, node 8: nearer in x/y than node 4, unreachable
  addCluster(f, 8.5, 0.0, 3);   // at node 4
  const FrontierChoice c = chooseFrontierTarget(g, f, 0, 0.0, config(), kSeesAll);
  ASSERT_TRUE(c.target.has_value());
  EXPECT_EQ(c.target->node, 4);
  EXPECT_EQ(c.target->frontier, 3);
  EXPECT_TRUE(c.give_up.empty());
  // Alone, it gives no target, and is still not given up: later windows may link the island.
  f.resize(3);
  const FrontierChoice alone = chooseFrontierTarget(g, f, 0, 0.0, config(), kSeesAll);
  EXPECT_FALSE(alone.target.has_value());
  EXPECT_TRUE(alone.give_up.empty());
}

TEST(FrontierTarget, AClusterNoNodeReachesIsGivenUp) {
  const GlobalGraph g = corridor();
  std::vector<Frontiers::Frontier> f;
  addCluster(f, 40.0, 0.0, 3);     // 32 m beyond node 4: beyond reach_m
  addCluster(f, -4.5, 0.0, 3, 0);  // at node 6
  f.push_back(Frontiers::Frontier{Vec3(-6.0, 0.0, kZ + 3.0), 0});  // a storey up: no node
  const FrontierChoice c = chooseFrontierTarget(g, f, 0, 0.0, config(), kSeesAll);
  // The strict pass finds node 6 and gives nothing up (the given-up list is the second pass's).
  ASSERT_TRUE(c.target.has_value());
  EXPECT_EQ(c.target->node, 6);
  EXPECT_TRUE(c.give_up.empty());
  // Without the reachable cluster the second pass gives up both, in cluster order.
  f.erase(f.begin() + 3, f.begin() + 6);
  const FrontierChoice none = chooseFrontierTarget(g, f, 0, 0.0, config(), kSeesAll);
  EXPECT_FALSE(none.target.has_value());
  ASSERT_EQ(none.give_up.size(), 2u);
  EXPECT_EQ(none.give_up[0].head<2>(), Vec2(40.0, 0.0));
  EXPECT_EQ(none.give_up[1], Vec3(-6.0, 0.0, kZ + 3.0));
}

TEST(FrontierTarget, OnlyNodesBeyondTheCleanRadiusReachAFrontier) {
  const GlobalGraph g = corridor();
  std::vector<Frontiers::Frontier> f;
  addCluster(f, 1.0, 1.0, 3);  // beside the robot: nodes 0 and 1 are nearer, within 3 m of it
  const FrontierChoice c = chooseFrontierTarget(g, f, 0, 0.0, config(), kSeesAll);
  ASSERT_TRUE(c.target.has_value());
  EXPECT_NE(c.target->node, 0);
  EXPECT_NE(c.target->node, 1);
  EXPECT_NE(c.target->node, 5);
  // Node 2 (4, 0) is 3.16 m from (1, 1), node 6 (-4, 0) 5.1 m: the x/y-nearest beyond 3 m.
  EXPECT_EQ(c.target->node, 2);
}

TEST(FrontierTarget, TiesGoToTheClusterThatComesFirst) {
  const GlobalGraph g = corridor();
  std::vector<Frontiers::Frontier> west_first, east_first;
  addCluster(west_first, -4.5, 0.0, 3);  // node 6, cost 4
  addCluster(west_first, 4.5, 0.0, 3);   // node 2, cost 4
  addCluster(east_first, 4.5, 0.0, 3);
  addCluster(east_first, -4.5, 0.0, 3);
  const FrontierChoice w = chooseFrontierTarget(g, west_first, 0, 0.0, config(), kSeesAll);
  const FrontierChoice e = chooseFrontierTarget(g, east_first, 0, 0.0, config(), kSeesAll);
  ASSERT_TRUE(w.target && e.target);
  EXPECT_EQ(w.target->node, 6);
  EXPECT_EQ(w.target->frontier, 0);
  EXPECT_EQ(e.target->node, 2);
  EXPECT_EQ(e.target->frontier, 0);
}

TEST(FrontierTarget, ClustersOfThreeSeenFromANodeComeFirst) {
  const GlobalGraph g = corridor();
  std::vector<Frontiers::Frontier> f;
  addCluster(f, 4.5, 0.0, 2);   // 0-1, a pair at node 2, cost 4
  addCluster(f, -6.5, 0.0, 3);  // 2-4, at node 7, cost 6
  addCluster(f, 8.5, 0.0, 3);   // 5-7, at node 4, cost 8
  const FrontierChoice strict = chooseFrontierTarget(g, f, 0, 0.0, config(), kSeesAll);
  ASSERT_TRUE(strict.target.has_value());
  EXPECT_EQ(strict.target->node, 7);  // the pair waits for the second pass
  // Node 7 cannot see its cluster: the strict pass takes the next node that does (node 6 is
  // only 2.5 m farther from the frontier), which is still cheaper than node 4.
  const Vec3 n7(-6.0, 0.0, kZ);
  const FrontierVisibility not7 = [&](const Vec3& n, const Vec3&) { return n != n7; };
  const FrontierChoice hidden = chooseFrontierTarget(g, f, 0, 0.0, config(), not7);
  ASSERT_TRUE(hidden.target.has_value());
  EXPECT_EQ(hidden.target->node, 6);
  EXPECT_EQ(hidden.target->frontier, 2);
  // No node sees anything: the second pass takes the nearest cluster of any size.
  const FrontierVisibility blind = [](const Vec3&, const Vec3&) { return false; };
  const FrontierChoice any = chooseFrontierTarget(g, f, 0, 0.0, config(), blind);
  ASSERT_TRUE(any.target.has_value());
  EXPECT_EQ(any.target->node, 2);
  EXPECT_EQ(any.target->frontier, 0);
  EXPECT_TRUE(any.give_up.empty());
}

TEST(FrontierTarget, AWatchdogEscapeSkipsNodesWithinItsMinimumDistance) {
  const GlobalGraph g = corridor();
  std::vector<Frontiers::Frontier> f;
  addCluster(f, -4.5, 0.0, 3);  // node 6, 4 m away
  addCluster(f, 8.5, 0.0, 3);   // node 4, 8 m away
  const FrontierChoice c = chooseFrontierTarget(g, f, 0, 5.0, config(), kSeesAll);
  ASSERT_TRUE(c.target.has_value());
  EXPECT_EQ(c.target->node, 4);
  // Both within 8 m (the comparison is <=): no target, nothing given up.
  const FrontierChoice none = chooseFrontierTarget(g, f, 0, 8.0, config(), kSeesAll);
  EXPECT_FALSE(none.target.has_value());
  EXPECT_TRUE(none.give_up.empty());
}

TEST(FrontierTarget, NoFrontiersGiveNoTargetAndTheCandidatesAreTheFallback) {
  GlobalGraph g = corridor();
  const FrontierChoice c = chooseFrontierTarget(g, {}, 0, 0.0, config(), kSeesAll);
  EXPECT_FALSE(c.target.has_value());
  EXPECT_TRUE(c.give_up.empty());
  // The loop falls back to the candidates; without any either, the global stage has no target
  // and the run ends (Termination::kNoCandidates) unless it returns home.
  EXPECT_TRUE(g.candidates().empty());
  EXPECT_FALSE(g.relocation(0, 3.0).has_value());
}

TEST(RelocationAttempts, AnObstacleStopDropsEdgesAndTheSecondGivesTheTargetUp) {
  RelocationAttempts a;
  const AfterRelocation first = a.afterDrive(DriveEnd::kObstacle, Vec2(4.2, 1.9), true);
  EXPECT_TRUE(first.drop_blocked_edges);
  EXPECT_FALSE(first.remove_refused_edge || first.give_up_candidate || first.give_up_frontier);
  EXPECT_EQ(a.attempts(Vec2(4.2, 1.9)), 1);
  // The cluster's representative moved by 0.4 m, within the same metre cell (4, 2).
  const AfterRelocation second = a.afterDrive(DriveEnd::kObstacle, Vec2(3.6, 2.3), true);
  EXPECT_TRUE(second.drop_blocked_edges && second.give_up_candidate && second.give_up_frontier);
  EXPECT_FALSE(second.remove_refused_edge);
  // A candidate target (no frontier) gives up its candidates only.
  a.afterDrive(DriveEnd::kObstacle, Vec2(-7.0, 0.0), false);
  const AfterRelocation node = a.afterDrive(DriveEnd::kObstacle, Vec2(-7.0, 0.0), false);
  EXPECT_TRUE(node.give_up_candidate);
  EXPECT_FALSE(node.give_up_frontier);
}

TEST(RelocationAttempts, TargetsAreCountedByTheirMetreCell) {
  RelocationAttempts a;
  a.afterDrive(DriveEnd::kObstacle, Vec2(0.4, 0.0), true);
  const AfterRelocation other = a.afterDrive(DriveEnd::kObstacle, Vec2(0.6, 0.0), true);
  EXPECT_FALSE(other.give_up_frontier);  // 0.4 rounds to 0, 0.6 to 1
  EXPECT_EQ(a.attempts(Vec2(0.0, 0.0)), 1);
  EXPECT_EQ(a.attempts(Vec2(1.0, 0.0)), 1);
}

TEST(RelocationAttempts, AFrontierStillThereAtTheSecondArrivalIsGivenUp) {
  RelocationAttempts a;
  const AfterRelocation first = a.afterDrive(DriveEnd::kReached, Vec2(5.0, 5.0), true);
  EXPECT_FALSE(first.drop_blocked_edges || first.remove_refused_edge || first.give_up_candidate ||
               first.give_up_frontier);
  const AfterRelocation second = a.afterDrive(DriveEnd::kReached, Vec2(5.0, 5.0), true);
  EXPECT_TRUE(second.give_up_frontier);
  EXPECT_FALSE(second.drop_blocked_edges || second.remove_refused_edge || second.give_up_candidate);
  // An arrival at a candidate is not an attempt.
  for (int i = 0; i < 3; ++i) {
    const AfterRelocation c = a.afterDrive(DriveEnd::kReached, Vec2(9.0, 9.0), false);
    EXPECT_FALSE(c.give_up_candidate || c.give_up_frontier);
  }
  EXPECT_EQ(a.attempts(Vec2(9.0, 9.0)), 0);
}

TEST(RelocationAttempts, StopsShortAndArrivalsShareTheCount) {
  RelocationAttempts a;
  a.afterDrive(DriveEnd::kObstacle, Vec2(2.0, 3.0), true);
  const AfterRelocation arrival = a.afterDrive(DriveEnd::kReached, Vec2(2.0, 3.0), true);
  EXPECT_TRUE(arrival.give_up_frontier);
  EXPECT_FALSE(arrival.give_up_candidate);
}

TEST(RelocationAttempts, ARefusedStepGivesTheTargetUpAtOnceWithoutCounting) {
  RelocationAttempts a;
  const AfterRelocation f = a.afterDrive(DriveEnd::kBlocked, Vec2(1.0, 1.0), true);
  EXPECT_TRUE(f.remove_refused_edge && f.drop_blocked_edges && f.give_up_candidate &&
              f.give_up_frontier);
  const AfterRelocation n = a.afterDrive(DriveEnd::kBlocked, Vec2(1.0, 1.0), false);
  EXPECT_TRUE(n.remove_refused_edge && n.drop_blocked_edges && n.give_up_candidate);
  EXPECT_FALSE(n.give_up_frontier);
  EXPECT_EQ(a.attempts(Vec2(1.0, 1.0)), 0);
}

TEST(RelocationAttempts, AnInterruptedOrTimedDriveTeachesNothing) {
  RelocationAttempts a;
  for (const DriveEnd d : {DriveEnd::kStopped, DriveEnd::kPeriod, DriveEnd::kStopped}) {
    const AfterRelocation r = a.afterDrive(d, Vec2(1.0, 1.0), true);
    EXPECT_FALSE(r.drop_blocked_edges || r.remove_refused_edge || r.give_up_candidate ||
                 r.give_up_frontier);
  }
  EXPECT_EQ(a.attempts(Vec2(1.0, 1.0)), 0);
}

}  // namespace
}  // namespace gg::explore
