// The scan floor model (world::applyScanFloor) on hand-made scans: a room's floor with height
// noise, a hole where no ray came back, a pit the scan saw through, and a wall.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "support/validation_message.h"
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "gg/common/error.h"
#include "gg/config/world_loader.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/body_check.h"
#include "gg/world/ground_truth.h"
#include "gg/world/reachability.h"
#include "gg/world/scan_floor.h"

namespace gg::world {
namespace {

constexpr double kRes = 0.05;

struct ScanSpec {
  int noise_cells = 0;    // floor tops jitter by up to this many cells, up or down
  bool hole = false;      // 0.3 x 0.3 m without a return at (2.0-2.3, 2.0-2.3)
  bool pit = false;       // a 1.5 x 1.5 m pit, 1 m deep, seen through, at (4.0-5.5, 4.0-5.5)
  bool patch = false;     // a 1.5 x 1.5 m patch never observed, at the pit's place
  double floor_z = 0.37;  // an odd height, on no voxel boundary of the robot's map
};

void setCell(octomap::OcTree& t, double x, double y, double z, bool occupied) {
  t.updateNode(
      octomap::point3d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)),
      occupied, /*lazy_eval=*/true);
}

// A 6 x 6 m room as a scanner sees it: a floor band one or two cells thick whose top jitters,
// observed free air above it up to 1.2 m, walls all round, never-observed cells below the floor.
octomap::OcTree makeScan(const ScanSpec& spec, unsigned seed = 7) {
  octomap::OcTree t(kRes);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> jitter(-spec.noise_cells, spec.noise_cells);
  std::uniform_int_distribution<int> thick(1, 2);
  const double base = std::round(spec.floor_z / kRes) * kRes;
  for (int j = 0; j < 120; ++j) {
    for (int i = 0; i < 120; ++i) {
      const double x = (i + 0.5) * kRes, y = (j + 0.5) * kRes;
      const bool wall = i < 2 || j < 2 || i >= 118 || j >= 118;
      const bool in_hole = spec.hole && x > 2.0 && x < 2.3 && y > 2.0 && y < 2.3;
      const bool in_pit = spec.pit && x > 4.0 && x < 5.5 && y > 4.0 && y < 5.5;
      const bool in_patch = spec.patch && x > 4.0 && x < 5.5 && y > 4.0 && y < 5.5;
      const int n = jitter(rng), th = thick(rng);
      const double top = base + n * kRes;
      if (wall) {
        for (double z = base - kRes; z < base + 1.5; z += kRes)
          setCell(t, x, y, z + 0.5 * kRes, true);
        continue;
      }
      if (in_patch) continue;  // no cell of the column observed
      if (in_pit) {
        setCell(t, x, y, base - 1.0 - 0.5 * kRes, true);
        for (double z = base - 1.0; z < base + 1.2; z += kRes)
          setCell(t, x, y, z + 0.5 * kRes, false);
        continue;
      }
      if (!in_hole) {
        for (int k = 1; k <= th; ++k) setCell(t, x, y, top - (k - 0.5) * kRes, true);
      }
      // A hole keeps never-observed cells in the floor band; the air above it was observed.
      for (double z = in_hole ? base + 0.2 : top; z < base + 1.2; z += kRes) {
        setCell(t, x, y, z + 0.5 * kRes, false);
      }
    }
  }
  t.updateInnerOccupancy();
  return t;
}

const Pose2 kStart{1.0, 1.0, 0.0};

GroundTruth load(const ScanSpec& spec, ScanFloorConfig::Model model, double noise = 0.1,
                 UnknownCells unknown = UnknownCells::kUnobserved) {
  ScanFloorConfig c;
  c.model = model;
  c.noise_m = noise;
  return groundTruthFromOctree(makeScan(spec), unknown, "scan", kStart, std::nullopt, c);
}

// The reachable floor, 0 when the start itself cannot stand.
double reachable(const GroundTruth& t) {
  try {
    return analyzeFloor(t, map::RobotConfig()).reachable_area_m2;
  } catch (const ConfigError&) {
    return 0.0;
  }
}

// Whether a world point is reachable by the robot's centre.
bool reachableAt(const GroundTruth& t, const FloorAnalysis& f, double x, double y) {
  const auto l = t.grid().localIndex(Vec3(x, y, t.bounds().min.z() + 0.5 * kRes));
  return l && f.reachable[f.index(l->x(), l->y())] != 0;
}

TEST(ScanFloorTest, AutoReadsAScanAndLeavesAnObstacleOnlyOctreeAlone) {
  const GroundTruth scan = load({}, ScanFloorConfig::Model::kAuto);
  ASSERT_TRUE(scan.scanFloor().has_value());
  EXPECT_NEAR(scan.scanFloor()->reference_z, 0.35, 1e-9);
  // graphgain's own ground_truth.bt holds no free cell: not a scan.
  octomap::OcTree obstacles(kRes);
  setCell(obstacles, 1.0, 1.0, 0.0, true);
  EXPECT_FALSE(groundTruthFromOctree(obstacles, UnknownCells::kFree, "gt", kStart, std::nullopt)
                   .scanFloor()
                   .has_value());
}

TEST(ScanFloorTest, AHoleWithoutReturnsBecomesFloorThatRaysEndOn) {
  ScanSpec spec;
  spec.hole = true;
  // With never-observed cells as free air (configs/real_maps/geb079_free.yaml) the hole is a
  // drop; as `unobserved` a LiDAR ray into it ends without a return.
  const GroundTruth raw_free = load(spec, ScanFloorConfig::Model::kNone, 0.1, UnknownCells::kFree);
  const GroundTruth model_free =
      load(spec, ScanFloorConfig::Model::kScan, 0.1, UnknownCells::kFree);
  EXPECT_FALSE(reachableAt(raw_free, analyzeFloor(raw_free, map::RobotConfig()), 2.15, 2.15));
  EXPECT_TRUE(reachableAt(model_free, analyzeFloor(model_free, map::RobotConfig()), 2.15, 2.15));
  EXPECT_GT(model_free.scanFloor()->hole_columns_filled, 30u);
  EXPECT_FALSE(model_free.scanHoleNear(2.15, 2.15, 0.42));
  // A LiDAR ray at the hole's centre ends on the floor, not on never-observed cells in it.
  const Vec3 origin(1.0, 2.15, 0.35 + 0.75);
  const Vec3 target(2.15, 2.15, 0.35);
  const auto cast = [&](const GroundTruth& t, CellState* hit) {
    sensor::LidarConfig lc;
    lc.unknown_returns = false;
    const sensor::SimulatedLidar lidar(t.grid(), lc);
    return lidar.castRay(origin, (target - origin).normalized(), hit);
  };
  CellState hit = CellState::kFree;
  cast(load(spec, ScanFloorConfig::Model::kNone), &hit);
  EXPECT_EQ(hit, CellState::kUnknown);
  const double d = cast(load(spec, ScanFloorConfig::Model::kScan), &hit);
  EXPECT_EQ(hit, CellState::kOccupied);
  EXPECT_NEAR(d, (target - origin).norm(), 0.1);
}

TEST(ScanFloorTest, APitWiderThanTheLargestHoleStaysADrop) {
  ScanSpec spec;
  spec.pit = true;
  const GroundTruth model = load(spec, ScanFloorConfig::Model::kScan);
  const FloorAnalysis floor = analyzeFloor(model, map::RobotConfig());
  EXPECT_FALSE(reachableAt(model, floor, 4.75, 4.75));
  // The scan saw down into it: a drop, whose refusal is a collision, not a scan hole.
  EXPECT_FALSE(model.scanHoleNear(4.75, 4.75, 0.42));
  const BodyCheck body(model.grid(), map::RobotConfig(), model.unknownCells());
  Refusal why;
  EXPECT_TRUE(std::isnan(body.groundAt(4.75, 4.75, 0.35, &why)));
  EXPECT_EQ(why.kind, RefusalKind::kDrop) << why.text;
  EXPECT_GT(model.scanFloor()->drop_columns, 600u);
  // The pit's bottom, 1 m down, is still there.
  const auto bottom = model.grid().localIndex(Vec3(4.75, 4.75, 0.35 - 1.0 - 0.5 * kRes));
  ASSERT_TRUE(bottom.has_value());
  EXPECT_EQ(model.grid().at(*bottom), CellState::kOccupied);
  // And the rest of the room is reachable around it.
  EXPECT_TRUE(reachableAt(model, floor, 5.5, 2.0));
  EXPECT_TRUE(reachableAt(model, floor, 2.0, 5.5));
}

TEST(ScanFloorTest, APatchTheScanNeverSawStaysAHoleWhoseRefusalsAreNamed) {
  ScanSpec spec;
  spec.patch = true;
  for (const UnknownCells unknown : {UnknownCells::kUnobserved, UnknownCells::kFree}) {
    const GroundTruth model = load(spec, ScanFloorConfig::Model::kScan, 0.1, unknown);
    EXPECT_TRUE(model.scanHoleNear(4.75, 4.75, 0.42)) << toString(unknown);
    EXPECT_TRUE(model.scanHoleNear(3.7, 4.75, 0.42)) << toString(unknown);  // over the edge
    EXPECT_FALSE(model.scanHoleNear(3.0, 3.0, 0.42)) << toString(unknown);
    // The ground truth refuses the patch by a rule the loop counts as a scan hole, not a
    // collision: unobserved floor where the never-observed cells stay unknown, a drop next to a
    // named hole where they became free.
    const BodyCheck body(model.grid(), map::RobotConfig(), model.unknownCells());
    Refusal why;
    EXPECT_TRUE(std::isnan(body.groundAt(4.75, 4.75, 0.35, &why))) << toString(unknown);
    EXPECT_EQ(why.kind, unknown == UnknownCells::kUnobserved ? RefusalKind::kUnobservedFloor
                                                             : RefusalKind::kDrop)
        << toString(unknown) << ": " << why.text;
    EXPECT_GT(model.scanFloor()->hole_columns_left, 600u);
    EXPECT_EQ(model.scanFloor()->drop_columns, 0u);
  }
}

TEST(ScanFloorTest, FloorNoiseWithinTheToleranceIsNotAStepField) {
  ScanSpec clean_spec;
  ScanSpec noisy;
  noisy.noise_cells = 3;  // +-0.15 m: two columns under one footprint can differ by 0.3 m
  const double clean = reachable(load(clean_spec, ScanFloorConfig::Model::kNone));
  const double raw = reachable(load(noisy, ScanFloorConfig::Model::kNone));
  const GroundTruth model = load(noisy, ScanFloorConfig::Model::kScan, 0.15);
  EXPECT_GT(clean, 25.0);
  EXPECT_LT(raw, 0.1 * clean);
  EXPECT_GT(reachable(model), 0.9 * clean);
  // Below the tolerance, the same noise stays what it is: a rough floor.
  EXPECT_LT(reachable(load(noisy, ScanFloorConfig::Model::kScan, 0.05)), 0.5 * clean);
}

TEST(ScanFloorTest, BadSettingsNameTheKey) {
  const auto message = [](const ScanFloorConfig& v) { return test::validationMessage(v); };
  ScanFloorConfig c;
  c.noise_m = -0.1;
  EXPECT_NE(message(c).find("source.floor.noise_m"), std::string::npos) << message(c);
  c = ScanFloorConfig();
  c.window_m = std::nan("");
  EXPECT_NE(message(c).find("source.floor.window_m"), std::string::npos) << message(c);
  c = ScanFloorConfig();
  c.band_m = 0.05;
  EXPECT_NE(message(c).find("band_m must be greater than noise_m"), std::string::npos);
  // In a world file: a wrong model or key names the file and the key.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gg_scan_floor";
  std::filesystem::create_directories(dir);
  const auto world = [&](const std::string& floor) {
    const std::string path = (dir / "w.yaml").string();
    std::ofstream(path) << "start: {x: 1.0, y: 1.0}\nsource: {file: x.bt, floor: " << floor
                        << "}\n";
    return path;
  };
  for (const auto& [floor, key] : {std::pair<std::string, std::string>{"{model: smooth}", "model"},
                                   {"{noise: 0.1}", "noise"},
                                   {"{max_hole_m: -1}", "max_hole_m"}}) {
    try {
      config::loadWorldSpec(world(floor));
      ADD_FAILURE() << floor;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("w.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << what;
    }
  }
}

// The Freiburg scans, when ../shared/data is there: the model fills the corridor's holes, and
// the tidy-up room's floor, rough by up to 0.25 m, becomes floor the robot can stand on.
TEST(ScanFloorTest, FreiburgScansGainFloor) {
  const std::string dir = GG_SHARED_DATA_DIR;
  if (!std::filesystem::exists(dir + "/fr_078_tidyup.bt")) GTEST_SKIP() << "no shared data";
  const std::string configs = std::string(GG_CONFIGS_DIR) + "/real_maps/";
  const GroundTruth fr = config::loadWorld(configs + "fr_078_tidyup.yaml");
  ASSERT_TRUE(fr.scanFloor().has_value());
  EXPECT_GT(reachable(fr), 20.0);
  const GroundTruth geb = config::loadWorld(configs + "geb079_free.yaml");
  ASSERT_TRUE(geb.scanFloor().has_value());
  EXPECT_GT(geb.scanFloor()->hole_columns_filled, 500u);
}

}  // namespace
}  // namespace gg::world
