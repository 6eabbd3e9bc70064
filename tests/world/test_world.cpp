#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "gg/common/error.h"
#include "gg/config/world_loader.h"
#include "gg/world/body_check.h"
#include "gg/world/reachability.h"
#include "gg/world/world_builder.h"

namespace gg::world {
namespace {

namespace fs = std::filesystem;

const std::string kUnitWorlds = std::string(GG_CONFIGS_DIR) + "/worlds/unit/";

WorldSpec roomSpec() { return config::loadWorldSpec(kUnitWorlds + "box_room.yaml"); }

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "gg_test_world";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(WorldBuilderTest, BoxRoomReachableAreaIsHandChecked) {
  const GroundTruth truth = buildWorld(roomSpec());
  const FloorAnalysis floor = analyzeFloor(truth, map::RobotConfig());
  // 94 x 94 centre cells of 0.1 m, see the comment in box_room.yaml.
  EXPECT_EQ(floor.reachable_cells, 94u * 94u);
  EXPECT_NEAR(floor.reachable_area_m2, 88.36, 1e-9);
  EXPECT_NEAR(floor.start_ground_z, 0.0, 1e-9);
}

TEST(WorldBuilderTest, WallThicknessAndFloorAreExact) {
  const GroundTruth truth = buildWorld(roomSpec());
  const DenseGrid& g = truth.grid();
  EXPECT_EQ(g.at(*g.localIndex(Vec3(5.0, -0.05, 1.0))), CellState::kOccupied);
  EXPECT_EQ(g.at(*g.localIndex(Vec3(5.0, -0.15, 1.0))), CellState::kOccupied);
  EXPECT_EQ(g.at(*g.localIndex(Vec3(5.0, 0.05, 1.0))), CellState::kFree);
  EXPECT_EQ(g.at(*g.localIndex(Vec3(5.0, 5.0, -0.05))), CellState::kOccupied);
  EXPECT_EQ(g.at(*g.localIndex(Vec3(5.0, 5.0, 0.05))), CellState::kFree);
}

TEST(WorldBuilderTest, ObstacleLaneBlocksAtTheRailing) {
  const GroundTruth truth = buildWorld(config::loadWorldSpec(kUnitWorlds + "obstacle_lane.yaml"));
  const FloorAnalysis floor = analyzeFloor(truth, map::RobotConfig());
  const DenseGrid& g = truth.grid();
  const auto reach = [&](double x, double y) {
    const auto l = g.localIndex(Vec3(x, y, 0.5));
    return floor.reachable[floor.index(l->x(), l->y())] == 1;
  };
  EXPECT_TRUE(reach(1.0, 0.0));
  EXPECT_TRUE(reach(4.5, 1.5));
  // The railing spans the lane: everything behind it is unreachable although the LiDAR sees it.
  EXPECT_FALSE(reach(6.0, 0.0));
  EXPECT_FALSE(reach(12.0, 0.0));
  // Centres from x = -0.7 (world edge -1 + radius) to the railing face 4.96 - 0.3, and 5.4 m
  // between the lane walls.
  const double area_before_railing = (4.96 - 0.3 + 0.7) * 5.4;
  EXPECT_NEAR(floor.reachable_area_m2, area_before_railing, 0.3);
}

TEST(WorldBuilderTest, ShrubDitchStepAndDoorAreUntraversable) {
  WorldSpec spec = config::loadWorldSpec(kUnitWorlds + "obstacle_lane.yaml");
  spec.railings.clear();
  const GroundTruth truth = buildWorld(spec);
  const FloorAnalysis floor = analyzeFloor(truth, map::RobotConfig());
  const DenseGrid& g = truth.grid();
  const auto reach = [&](double x, double y) {
    const auto l = g.localIndex(Vec3(x, y, 0.5));
    return floor.reachable[floor.index(l->x(), l->y())] == 1;
  };
  EXPECT_TRUE(reach(8.0, 0.0));
  // The shrubs overlap each other across the lane: the robot cannot pass, the sensor sees over.
  EXPECT_FALSE(reach(10.0, 0.0));
  EXPECT_FALSE(reach(12.0, 0.0));
  spec.shrubs.clear();
  const FloorAnalysis f2 = analyzeFloor(buildWorld(spec), map::RobotConfig());
  const auto reach2 = [&](double x, double y) {
    const auto l = g.localIndex(Vec3(x, y, 0.5));
    return f2.reachable[f2.index(l->x(), l->y())] == 1;
  };
  EXPECT_TRUE(reach2(12.0, 0.0));
  EXPECT_FALSE(reach2(15.0, 0.0));  // ditch: a negative obstacle
  EXPECT_FALSE(reach2(17.0, 0.0));  // the ditch spans the lane
}

TEST(WorldBuilderTest, RampIsClimbedAndStepIsNot) {
  WorldSpec spec = roomSpec();
  spec.steps.push_back({Vec2(6.0, 0.0), Vec2(10.0, 4.0), 0.5, {}});
  spec.ramps.push_back({Vec2(2.0, 7.0), Vec2(8.0, 7.0), 2.0, 0.5, {}, {}});
  const GroundTruth truth = buildWorld(spec);
  const FloorAnalysis floor = analyzeFloor(truth, map::RobotConfig());
  const DenseGrid& g = truth.grid();
  const auto at = [&](double x, double y) {
    return floor.index(g.localIndex(Vec3(x, y, 0.5))->x(), g.localIndex(Vec3(x, y, 0.5))->y());
  };
  EXPECT_EQ(floor.reachable[at(8.0, 2.0)], 0);
  ASSERT_EQ(floor.reachable[at(7.5, 7.0)], 1);
  EXPECT_GT(floor.ground[at(7.5, 7.0)], 0.3);
}

TEST(WorldBuilderTest, BadStartPosesAreRejectedWithAMessage) {
  WorldSpec spec = roomSpec();
  spec.start = {20.0, 5.0, 0.0};
  try {
    analyzeFloor(buildWorld(spec), map::RobotConfig());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the world"), std::string::npos) << e.what();
  }
  spec.start = {0.1, 5.0, 0.0};
  EXPECT_THROW(analyzeFloor(buildWorld(spec), map::RobotConfig()), ConfigError);
  spec.start = {5.0, 5.0, 0.0};
  spec.cylinders.push_back({Vec2(5.0, 5.0), 0.5, 2.0, {}});
  try {
    analyzeFloor(buildWorld(spec), map::RobotConfig());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("inside an obstacle"), std::string::npos) << e.what();
  }
}

TEST(WorldYamlTest, UnknownKeyWrongTypeNegativeAndNanAreNamed) {
  const std::string base = "bounds: {min: [0, 0, -1], max: [5, 5, 3]}\nstart: {x: 1, y: 1}\n";
  const auto expectError = [&](const std::string& extra, const std::string& needle) {
    const std::string path = writeTemp("bad.yaml", base + extra);
    try {
      config::loadWorldSpec(path);
      ADD_FAILURE() << "no error for: " << extra;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  expectError("colour: red\n", "colour: unknown key");
  expectError("walls: [{from: [0, 0], to: [1, 0], thickness: thick}]\n",
              "walls[0].thickness: expected a number");
  expectError("walls: [{from: [0, 0], to: [1, 0], height: -2}]\n", "walls[0].height");
  expectError("shrubs: [{center: [1, 1], radius: .nan}]\n", "shrubs[0].radius");
  expectError("resolution: -0.1\n", "resolution");
  expectError("boxes: [{min: [0, 0], max: [1, 1, 1]}]\n", "boxes[0].min");
}

TEST(WorldYamlTest, MissingAndMalformedFilesGiveInputErrors) {
  EXPECT_THROW(config::loadWorldSpec("/nonexistent/world.yaml"), InputError);
  const std::string path = writeTemp("broken.yaml", "walls: [ {from: [0, 0\n");
  try {
    config::loadWorldSpec(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml"), std::string::npos);
  }
}

TEST(WorldFileTest, OctreeRoundTripKeepsOccupiedCells) {
  const GroundTruth truth = buildWorld(roomSpec());
  const std::string path = (fs::temp_directory_path() / "gg_room.bt").string();
  truth.writeOctree(path);
  config::WorldOverrides o;
  o.start = truth.start();
  const std::string yaml = writeTemp(
      "room_from_bt.yaml", "start: {x: 5, y: 5}\nsource: {file: " + path + ", unknown: free}\n");
  const GroundTruth back = config::loadWorld(yaml);
  EXPECT_EQ(back.grid().count(CellState::kOccupied), truth.grid().count(CellState::kOccupied));
  EXPECT_EQ(analyzeFloor(back, map::RobotConfig()).reachable_cells, 94u * 94u);
}

TEST(WorldFileTest, BadOctreeFilesAreRejected) {
  config::WorldOverrides o;
  o.start = Pose2{0, 0, 0};
  EXPECT_THROW(config::loadWorld("/nonexistent/map.bt", o), InputError);
  const std::string garbage = writeTemp("garbage.bt", "this is not an octree\n");
  EXPECT_THROW(config::loadWorld(garbage, o), InputError);
  // A truncated copy of a valid file.
  const GroundTruth truth = buildWorld(roomSpec());
  const std::string full = (fs::temp_directory_path() / "gg_full.bt").string();
  truth.writeOctree(full);
  std::ifstream in(full, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = writeTemp("cut.bt", bytes.substr(0, bytes.size() / 2));
  try {
    config::loadWorld(cut, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.bt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(config::loadWorld(writeTemp("empty.ply", ""), o), InputError);
  EXPECT_THROW(config::loadWorld(garbage, {}), ConfigError);  // no start pose
}

TEST(WorldFileTest, SharedRealMapsLoad) {
  const std::string dir = GG_SHARED_DATA_DIR;
  if (!fs::exists(dir + "/geb079.bt")) GTEST_SKIP() << "no shared data";
  config::WorldOverrides o;
  o.start = Pose2{0.0, 0.0, 0.0};
  o.start_probe_z = 0.65;
  const GroundTruth geb = config::loadWorld(dir + "/geb079.bt", o);
  EXPECT_NEAR(geb.resolution(), 0.08, 1e-9);
  EXPECT_GT(geb.grid().count(CellState::kOccupied), 10000u);
  EXPECT_NEAR(geb.bounds().max.x() - geb.bounds().min.x(), 39.0 + 2 * 0.08, 0.2);
  const GroundTruth fr = config::loadWorld(dir + "/fr_078_tidyup.bt", o);
  EXPECT_NEAR(fr.resolution(), 0.05, 1e-9);
  o.start = Pose2{0.0, 0.0, 0.0};
  const GroundTruth flat = config::loadWorld(dir + "/meshFlat.stl", o);
  EXPECT_GT(flat.grid().count(CellState::kOccupied), 1000u);
}

TEST(WorldBuilderTest, NotStandableStartsSayWhy) {
  // On the edge of a 0.4 m step: the footprint spans the step.
  WorldSpec spec = roomSpec();
  spec.steps.push_back({Vec2(5.0, 0.0), Vec2(10.0, 10.0), 0.4, {}});
  spec.start = {5.0, 5.0, 0.0};
  try {
    analyzeFloor(buildWorld(spec), map::RobotConfig());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("untraversable"), std::string::npos) << e.what();
  }
  // Without a probe height (real maps) the start stands on the lowest standable surface, and a
  // probe outside the world's z bounds names z, the bounds and the option.
  spec = roomSpec();
  GroundTruth truth = buildWorld(spec);
  GroundTruth no_probe(truth.name(), truth.grid(), truth.start(), std::nullopt);
  const FloorAnalysis lowest = analyzeFloor(no_probe, map::RobotConfig());
  EXPECT_NEAR(lowest.start_ground_z, spec.floor_height, 1e-9);
  EXPECT_NE(lowest.start_ground_source.find("lowest standable"), std::string::npos);
  GroundTruth high_probe(truth.name(), truth.grid(), truth.start(), 40.0);
  try {
    analyzeFloor(high_probe, map::RobotConfig());
    FAIL();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("z = 40"), std::string::npos) << what;
    EXPECT_NE(what.find("--probe-z"), std::string::npos) << what;
  }
}

// A scanned floor with the defects of real data: a never-observed hole in the floor and a
// never-observed speckle cell at body height. Under `unobserved` the map's own observed cells
// decide (the hole is unobserved floor, the speckle is no obstacle); under `occupied` both are
// solid; under `free` the hole is a drop.
TEST(UnknownCellsTest, ScannedFloorWithHolesAndSpeckle) {
  octomap::OcTree tree(0.1);
  for (double x = 0.05; x < 6.0; x += 0.1) {
    for (double y = 0.05; y < 3.0; y += 0.1) {
      const bool hole = x > 2.0 && x < 2.4 && y > 1.0 && y < 2.0;
      if (!hole) tree.updateNode(x, y, -0.05, true);
      for (double z = 0.05; z < 2.0; z += 0.1) {
        const bool speckle = std::abs(x - 4.05) < 0.01 && std::abs(y - 1.55) < 0.01 && z < 0.5;
        if (!speckle) tree.updateNode(x, y, z, false);
      }
    }
  }
  const Pose2 start{1.0, 1.5, 0.0};
  const auto area = [&](UnknownCells u) {
    return analyzeFloor(groundTruthFromOctree(tree, u, "scan", start, std::nullopt),
                        map::RobotConfig())
        .reachable_area_m2;
  };
  const double unobserved = area(UnknownCells::kUnobserved);
  const double opaque = area(UnknownCells::kOpaque);
  const double free = area(UnknownCells::kFree);
  // The hole and the speckle only lose area under the other two policies.
  EXPECT_GT(unobserved, opaque);
  EXPECT_GT(unobserved, free);
  // Under unobserved the robot reaches the far end, past both defects.
  const GroundTruth t =
      groundTruthFromOctree(tree, UnknownCells::kUnobserved, "scan", start, std::nullopt);
  const FloorAnalysis f = analyzeFloor(t, map::RobotConfig());
  const auto far = t.grid().localIndex(Vec3(5.5, 1.5, 0.5));
  ASSERT_TRUE(far.has_value());
  EXPECT_EQ(f.reachable[f.index(far->x(), far->y())], 1);
}

TEST(BodyCheckTest, TheBodyMayTouchAWallButNotOverlapIt) {
  const GroundTruth truth = buildWorld(roomSpec());
  const map::RobotConfig robot;  // radius 0.3 m
  const BodyCheck body(truth.grid(), robot, truth.unknownCells());
  const FloorAnalysis floor = analyzeFloor(truth, robot);
  const auto reachable = [&](double x) {
    const auto l = truth.grid().localIndex(Vec3(x, 5.0, 0.5));
    return floor.reachable[floor.index(l->x(), l->y())] == 1;
  };
  // The east wall's inner face is x = 10. At x = 9.7 the disc touches it: no overlap.
  EXPECT_NEAR(body.groundAt(9.7, 5.0, 0.0), 0.0, 1e-9);
  Refusal why;
  EXPECT_TRUE(std::isnan(body.groundAt(9.71, 5.0, 0.0, &why)));
  EXPECT_EQ(why.kind, RefusalKind::kBodyCollision) << why.text;
  EXPECT_NE(why.text.find("body collision"), std::string::npos) << why.text;
  // The floor analysis quantises the centre to its column: x = 9.7 lies in the column
  // [9.7, 9.8), whose centre's footprint holds a wall cell, so it refuses the robot 0.3 m from
  // the face; the column [9.6, 9.7) is standable, and so is 9.65 exactly.
  EXPECT_FALSE(reachable(9.7));
  EXPECT_TRUE(reachable(9.65));
  EXPECT_NEAR(body.groundAt(9.65, 5.0, 0.0), 0.0, 1e-9);
  // Outside the world, and with the ground far from the reference, it cannot stand.
  EXPECT_TRUE(std::isnan(body.groundAt(20.0, 5.0, 0.0, &why)));
  EXPECT_EQ(why.kind, RefusalKind::kOutsideWorld);
  EXPECT_EQ(why.text, "outside the world");
  // 1 m above the floor no column has floor within the step limit: a drop.
  EXPECT_TRUE(std::isnan(body.groundAt(5.0, 5.0, 1.0, &why)));
  EXPECT_EQ(why.kind, RefusalKind::kDrop) << why.text;
  EXPECT_STREQ(toString(why.kind), "drop");
}

}  // namespace
}  // namespace gg::world
