// Graph reach over time (GraphReachMeter) on the hand-checked box room, and against the
// one-shot graphReach() as the oracle on random graphs grown in steps.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gg/config/world_loader.h"
#include "gg/explore/coverage_meter.h"
#include "gg/explore/graph_reach_meter.h"
#include "gg/world/world_builder.h"

namespace gg::explore {
namespace {

class GraphReachMeterTest : public ::testing::Test {
 protected:
  GraphReachMeterTest()
      : truth_(world::buildWorld(
            config::loadWorldSpec(std::string(GG_CONFIGS_DIR) + "/worlds/unit/box_room.yaml"))),
        floor_(world::analyzeFloor(truth_, robot_)) {}

  // A node (a sensor position) standing on the room's floor at (x, y).
  Vec3 node(double x, double y) const {
    const Vec3 c = truth_.grid().cellCenter(world::Index3(0, 0, 0));
    const int i = static_cast<int>(std::floor((x - c.x()) / 0.1 + 0.5));
    const int j = static_cast<int>(std::floor((y - c.y()) / 0.1 + 0.5));
    return Vec3(x, y, floor_.ground[floor_.index(i, j)] + robot_.sensor_height);
  }

  map::RobotConfig robot_;
  world::GroundTruth truth_;
  world::FloorAnalysis floor_;
  const double step_ = 0.2 + 0.3;  // max_step + map resolution, as the explorer passes
};

TEST_F(GraphReachMeterTest, HandCountedDiscsAddUpAsTheGraphGrows) {
  // 94 x 94 reachable columns of 0.1 m (centres 0.35 ... 9.65 m). With a radius of 0.95 m a node
  // on a column centre reaches the columns at (0.1 i, 0.1 j) with i^2 + j^2 <= 90: 293 of them
  // (no lattice point lies on the circle, so rounding cannot decide a column).
  ASSERT_EQ(floor_.reachable_cells, 94u * 94u);
  GraphReachMeter meter(truth_, floor_, robot_.sensor_height, step_, 0.95);
  std::vector<Vec3> graph;
  meter.update(graph);
  EXPECT_EQ(meter.reachedColumns(), 0u);
  EXPECT_EQ(meter.fraction(), 0.0);
  graph.push_back(node(5.05, 5.05));
  meter.update(graph);
  EXPECT_EQ(meter.reachedColumns(), 293u);
  // A second disc 3 m away adds another 293; one on the first adds nothing.
  graph.push_back(node(2.05, 5.05));
  graph.push_back(node(5.05, 5.05));
  meter.update(graph);
  EXPECT_EQ(meter.reachedColumns(), 586u);
  // Next to the wall only the columns from x = 0.35 m count: i >= -1 of the disc, 175.
  graph.push_back(node(0.45, 1.05 + 7.0));
  meter.update(graph);
  EXPECT_EQ(meter.reachedColumns(), 586u + 175u);
  // A node 2 m above the floor stands on no ground the columns share.
  graph.push_back(node(8.05, 2.05) + Vec3(0.0, 0.0, 2.0));
  meter.update(graph);
  EXPECT_EQ(meter.reachedColumns(), 761u);
  EXPECT_DOUBLE_EQ(meter.fraction(), 761.0 / (94.0 * 94.0));
}

TEST_F(GraphReachMeterTest, MatchesTheOneShotCountAtEveryStepOfARandomGraph) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-0.5, 10.5);
  std::uniform_real_distribution<double> dz(-0.6, 0.6);
  for (const double radius : {1.0, 0.5, 2.3}) {
    GraphReachMeter meter(truth_, floor_, robot_.sensor_height, step_, radius);
    std::vector<Vec3> graph;
    for (int batch = 0; batch < 12; ++batch) {
      for (int k = 0; k < 7; ++k) graph.emplace_back(xy(rng), xy(rng), 0.75 + dz(rng));
      meter.update(graph);
      EXPECT_EQ(meter.fraction(),
                graphReach(truth_, floor_, graph, robot_.sensor_height, step_, radius))
          << "radius " << radius << " batch " << batch;
    }
    EXPECT_GT(meter.fraction(), 0.0);
  }
}

}  // namespace
}  // namespace gg::explore
