// The built-in world railing_alcove.yaml: the railing of Fig. 2 of the Graph Gain paper plus an
// alcove behind it that no pose in front of the railing can see, so that only a robot that
// drives around the railing's end completes the map. These tests pin that claim on the ground
// truth: the alcove is reachable floor, the back part is reached only through the gap at the
// railing's end, no ray from a front pose reaches the alcove's floor or sensor-height slab, and
// the railing still lets the front see much of the rest of the back part.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gg/config/world_loader.h"
#include "gg/map/robot_config.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/reachability.h"

namespace gg::world {
namespace {

const std::string kWorld = std::string(GG_CONFIGS_DIR) + "/worlds/railing_alcove.yaml";

// The layout of railing_alcove.yaml (see its header comment). The railing runs along y = 12 and
// its end post reaches x = 18.44; the alcove's core is the part of the alcove south of the east
// wall's end (y = 18.1), which the geometry hides from every front pose. The strip between that
// end and the north wall is the alcove's entrance and may be partly visible from the front.
constexpr double kRailingY = 12.0;
constexpr double kRailingEndX = 18.44;
constexpr double kAlcoveMinX = 0.0;       // the west wall's inner face
constexpr double kAlcoveMaxX = 5.9;       // the alcove's east wall, inner face
constexpr double kAlcoveMinY = 15.1;      // the alcove's south wall, inner face
constexpr double kAlcoveCoreMaxY = 18.1;  // the end of the alcove's east wall
constexpr double kAlcoveMaxY = 20.0;      // the north wall's inner face

// Sampling of the visibility test. Front poses on a 0.5 m grid and alcove targets on a 0.4 m
// grid (plus the core's exposed edges at full resolution) keep it under 300,000 ray checks, so
// that it takes well under a second, also under ASan and UBSan.
constexpr int kPoseStride = 5;    // columns of 0.1 m between front poses
constexpr int kTargetStride = 4;  // columns of 0.1 m between alcove targets

struct Column {
  int i = 0;
  int j = 0;
  Vec3 centre = Vec3::Zero();  // the column centre at its ground height
};

// Loads the world and its floor analysis once: every test reads the same ground truth.
class RailingAlcoveTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    truth_ = new GroundTruth(config::loadWorld(kWorld));
    floor_ = new FloorAnalysis(analyzeFloor(*truth_, map::RobotConfig{}));
  }
  static void TearDownTestSuite() {
    delete floor_;
    delete truth_;
    floor_ = nullptr;
    truth_ = nullptr;
  }

  static const GroundTruth& truth() { return *truth_; }
  static const FloorAnalysis& floor() { return *floor_; }

  static bool reachable(int i, int j) { return floor_->reachable[floor_->index(i, j)] == 1; }
  // The local index of the column that contains (x, y); its z is meaningless.
  static Index3 columnAt(double x, double y) {
    return truth_->grid().globalIndex(Vec3(x, y, 0.0)) - truth_->grid().origin();
  }
  static bool reachableAt(double x, double y) {
    const Index3 l = columnAt(x, y);
    return reachable(l.x(), l.y());
  }
  static Vec3 centreOf(int i, int j) {
    const Vec3 c = truth_->grid().cellCenter(Index3(i, j, 0));
    return Vec3(c.x(), c.y(), floor_->ground[floor_->index(i, j)]);
  }

  static bool inAlcoveCore(const Vec3& c) {
    return c.x() > kAlcoveMinX && c.x() < kAlcoveMaxX && c.y() > kAlcoveMinY &&
           c.y() < kAlcoveCoreMaxY;
  }
  static bool inAlcove(const Vec3& c) {
    return c.x() > kAlcoveMinX && c.x() < kAlcoveMaxX && c.y() > kAlcoveMinY && c.y() < kAlcoveMaxY;
  }

  // Reachable columns whose centres satisfy `keep`, every `stride` columns of the global grid
  // (global indices, so that the samples lie on whole multiples of the stride in metres).
  template <typename Keep>
  static std::vector<Column> reachableColumns(int stride, Keep keep) {
    std::vector<Column> out;
    const Index3& origin = truth_->grid().origin();
    for (int j = 0; j < floor_->ny; ++j) {
      for (int i = 0; i < floor_->nx; ++i) {
        if ((origin.x() + i) % stride != 0 || (origin.y() + j) % stride != 0) continue;
        if (!reachable(i, j)) continue;
        const Vec3 c = centreOf(i, j);
        if (keep(c)) out.push_back({i, j, c});
      }
    }
    return out;
  }

  // The sensor of a robot standing on a column: ground + sensor height. The floor lies at 0 m,
  // on a face of the 0.3 m map grid, so this is also map::standingSensorPosition's point.
  static Vec3 sensorAt(const Vec3& ground_point) {
    return ground_point + Vec3(0.0, 0.0, map::RobotConfig{}.sensor_height);
  }

  // Whether a LiDAR at `sensor` could return from `target`: the target lies within the range
  // and the ray towards it meets nothing before it. A ray aimed at a floor point enters the
  // floor exactly there, so only a hit clearly before the target counts as blocked; a wall
  // stops a ray well before, as reachable columns lie 0.35 m or more from every wall face.
  static bool visible(const sensor::SimulatedLidar& lidar, const Vec3& sensor, const Vec3& target) {
    const Vec3 delta = target - sensor;
    const double distance = delta.norm();
    if (distance > lidar.config().max_range) return false;
    const double hit = lidar.castRay(sensor, delta / distance);
    return hit < 0.0 || hit >= distance - 1e-3;
  }

  static GroundTruth* truth_;
  static FloorAnalysis* floor_;
};

GroundTruth* RailingAlcoveTest::truth_ = nullptr;
FloorAnalysis* RailingAlcoveTest::floor_ = nullptr;

TEST_F(RailingAlcoveTest, AlcoveIsReachableFloor) {
  // The robot's centre keeps 0.3 m (plus the half cell of the footprint rule) from the walls, so
  // its reachable centres in the core are x = 0.35 to 5.55 and y = 15.45 to 18.05: 53 x 27
  // columns, 14.31 m^2. North of the east wall's end the alcove's reachable floor runs up to
  // y = 19.65 and, past the wall's end, into the entrance, where the hand count stops.
  std::size_t alcove = 0, core = 0;
  for (int j = 0; j < floor().ny; ++j) {
    for (int i = 0; i < floor().nx; ++i) {
      const Vec3 c = truth().grid().cellCenter(Index3(i, j, 0));
      if (!inAlcove(c)) continue;
      const bool inner = c.x() > 0.3 && c.x() < 5.6 && c.y() > 15.4 && c.y() < 19.7;
      if (inAlcoveCore(c) || inner) {
        EXPECT_EQ(reachable(i, j), inner) << "column (" << c.x() << ", " << c.y() << ")";
      }
      if (!reachable(i, j)) continue;
      ++alcove;
      if (inAlcoveCore(c)) ++core;
    }
  }
  EXPECT_EQ(core, 53u * 27u);
  EXPECT_GE(alcove, 53u * 43u);
  RecordProperty("alcove_reachable_cells", static_cast<int>(alcove));
  // The entrance between the east wall's end and the north wall lets the robot in.
  EXPECT_TRUE(reachableAt(6.0, 19.05));
}

TEST_F(RailingAlcoveTest, BackPartIsReachedOnlyThroughTheGap) {
  // The fill starts at the start, in the front part, and reaches the back part.
  EXPECT_LT(truth().start().y, kRailingY);
  EXPECT_TRUE(reachableAt(19.2, 12.05));  // in the gap
  EXPECT_TRUE(reachableAt(3.0, 13.5));    // the band between the railing and the alcove
  EXPECT_TRUE(reachableAt(12.0, 18.0));   // the back part's middle
  // The fill is 4-connected, so every path from the front to the back crosses both rows of
  // columns next to the railing's line. Reachable columns in those rows lie only in the gap.
  for (const double y : {kRailingY - 0.05, kRailingY + 0.05}) {
    const int j = columnAt(0.0, y).y();
    int crossings = 0;
    for (int i = 0; i < floor().nx; ++i) {
      if (!reachable(i, j)) continue;
      const double x = truth().grid().cellCenter(Index3(i, j, 0)).x();
      EXPECT_GT(x, kRailingEndX) << "reachable column (" << x << ", " << y << ") at the railing";
      ++crossings;
    }
    EXPECT_GT(crossings, 0) << "no way through the gap in the row y = " << y;
  }
}

TEST_F(RailingAlcoveTest, AlcoveIsHiddenFromEveryFrontPose) {
  const sensor::SimulatedLidar lidar(truth().grid(), sensor::lidarConfigFor(truth()));
  // Front poses: the reachable front columns on a 0.5 m grid, plus, every 0.5 m along x, the
  // front column closest to the railing, which looks farthest into the back part.
  std::vector<Column> poses =
      reachableColumns(kPoseStride, [](const Vec3& c) { return c.y() < kRailingY; });
  const Index3& origin = truth().grid().origin();
  for (int i = 0; i < floor().nx; ++i) {
    if ((origin.x() + i) % kPoseStride != 0) continue;
    for (int j = floor().ny - 1; j >= 0; --j) {
      const Vec3 c = truth().grid().cellCenter(Index3(i, j, 0));
      if (c.y() < kRailingY && reachable(i, j)) {
        poses.push_back({i, j, centreOf(i, j)});
        break;
      }
    }
  }
  // Alcove targets: the core's reachable columns every 0.4 m, plus at full resolution its north
  // row and east column, which face the entrance and are the least deep in the walls' shadow.
  std::vector<Column> targets = reachableColumns(kTargetStride, inAlcoveCore);
  for (const Column& c : reachableColumns(1, inAlcoveCore)) {
    const bool north_row = !inAlcoveCore(c.centre + Vec3(0.0, 0.1, 0.0));
    const bool east_column = !reachable(c.i + 1, c.j);
    const Index3 global = truth().grid().origin() + Index3(c.i, c.j, 0);
    const bool sampled = global.x() % kTargetStride == 0 && global.y() % kTargetStride == 0;
    if ((north_row || east_column) && !sampled) targets.push_back(c);
  }
  ASSERT_GT(poses.size(), 800u);
  ASSERT_GT(targets.size(), 150u);
  std::size_t checks = 0, rays = 0, seen = 0;
  for (const Column& pose : poses) {
    const Vec3 sensor = sensorAt(pose.centre);
    for (const Column& target : targets) {
      // Its floor point, and the point at sensor height above it (the slab the planner and
      // the coverage meter look at).
      for (const Vec3& point : {target.centre, sensorAt(target.centre)}) {
        ++checks;
        if ((point - sensor).norm() <= lidar.config().max_range) ++rays;
        if (!visible(lidar, sensor, point)) continue;
        ++seen;
        ADD_FAILURE() << "alcove point (" << point.x() << ", " << point.y() << ", " << point.z()
                      << ") is visible from the front pose (" << sensor.x() << ", " << sensor.y()
                      << ", " << sensor.z() << ")";
        if (seen > 10) return;
      }
    }
  }
  EXPECT_EQ(seen, 0u);
  RecordProperty("poses", static_cast<int>(poses.size()));
  RecordProperty("targets", static_cast<int>(targets.size()));
  RecordProperty("checks", static_cast<int>(checks));
  RecordProperty("rays_cast", static_cast<int>(rays));

  // The same check does see into the entrance strip north of the core from some front pose, so
  // the walls, not the check, hide the core.
  const std::vector<Column> strip =
      reachableColumns(kPoseStride, [](const Vec3& c) { return inAlcove(c) && !inAlcoveCore(c); });
  ASSERT_FALSE(strip.empty());
  bool strip_seen = false;
  for (const Column& pose : poses) {
    for (const Column& target : strip) {
      strip_seen = strip_seen || visible(lidar, sensorAt(pose.centre), sensorAt(target.centre));
    }
    if (strip_seen) break;
  }
  EXPECT_TRUE(strip_seen);
}

TEST_F(RailingAlcoveTest, RailingLetsTheFrontSeeTheRestOfTheBackPart) {
  const sensor::SimulatedLidar lidar(truth().grid(), sensor::lidarConfigFor(truth()));
  const Index3 start_column = columnAt(truth().start().x, truth().start().y);
  const Vec3 start = sensorAt(centreOf(start_column.x(), start_column.y()));
  // Between the rails: the band in front of the alcove and the back part's middle.
  EXPECT_TRUE(visible(lidar, start, sensorAt(Vec3(3.05, 13.55, 0.0))));
  EXPECT_TRUE(visible(lidar, start, sensorAt(Vec3(12.05, 18.05, 0.0))));
  // From the start alone, most of the reachable back part outside the alcove that lies within
  // the LiDAR's range is seen at sensor height through the railing.
  std::size_t in_range = 0, seen = 0;
  for (const Column& c : reachableColumns(
           kPoseStride, [](const Vec3& p) { return p.y() > kRailingY && !inAlcove(p); })) {
    const Vec3 target = sensorAt(c.centre);
    if ((target - start).norm() > lidar.config().max_range) continue;
    ++in_range;
    if (visible(lidar, start, target)) ++seen;
  }
  ASSERT_GT(in_range, 100u);
  EXPECT_GT(seen, in_range / 2) << seen << " of " << in_range;
  RecordProperty("back_seen_from_start", static_cast<int>(seen));
  RecordProperty("back_in_range_of_start", static_cast<int>(in_range));

  // The simulated scan from the start agrees: it returns from the floor behind the railing, and
  // no return lies in the alcove's core below the top of its walls.
  sensor::Scan scan;
  lidar.scan(start, truth().start().yaw, scan);
  std::size_t back_floor = 0;
  for (const Vec3& p : scan.points) {
    if (p.y() > kRailingY + 0.1 && std::abs(p.z()) < 0.01 && !inAlcove(p)) ++back_floor;
    EXPECT_FALSE(inAlcoveCore(p) && p.z() < 2.5)
        << "scan point (" << p.x() << ", " << p.y() << ", " << p.z() << ") in the alcove";
  }
  EXPECT_GT(back_floor, 0u);
}

}  // namespace
}  // namespace gg::world
