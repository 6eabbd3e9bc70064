// The run files of a world of several storeys (issue #23): one top view per storey (truth and
// map), the storey of every trajectory sample and snapshot node, and which V_ch points the
// snapshot's hull was built from. On the two-deck world, whose columns under the deck hold a
// floor cell of each storey.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gg/config/world_loader.h"
#include "gg/explore/explore_output.h"
#include "gg/world/known_map.h"
#include "gg/world/world_builder.h"

namespace gg::explore {
namespace {

namespace fs = std::filesystem;

struct Rgb {
  int r, g, b;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};
std::ostream& operator<<(std::ostream& os, const Rgb& c) {
  return os << '(' << c.r << ", " << c.g << ", " << c.b << ')';
}

const Rgb kReachable{170, 220, 170};
const Rgb kObstacle{90, 90, 90};
const Rgb kUnknown{128, 128, 128};
const Rgb kFree{255, 255, 255};

class StoreyPicturesTest : public ::testing::Test {
 protected:
  StoreyPicturesTest()
      : truth_(world::buildWorld(
            config::loadWorldSpec(std::string(GG_CONFIGS_DIR) + "/worlds/unit/two_decks.yaml"))),
        floor_(world::analyzeFloor(truth_, robot_)),
        map_(map::MapConfig(), map::chooseFrameOrigin(truth_.bounds(), map::MapConfig())) {}

  // The pixel of the column holding (x, y): rasters are north up, one pixel per column.
  Rgb pixel(const io::RgbImage& img, double x, double y) const {
    const auto l = truth_.grid().localIndex(Vec3(x, y, truth_.bounds().min.z()));
    EXPECT_TRUE(l.has_value());
    const std::size_t at =
        3 * (static_cast<std::size_t>(floor_.ny - 1 - l->y()) * img.width + l->x());
    return {img.rgb[at], img.rgb[at + 1], img.rgb[at + 2]};
  }
  Vec3 onFloor(double x, double y) const { return Vec3(x, y, 0.2 + robot_.sensor_height); }
  Vec3 onDeck(double x, double y) const { return Vec3(x, y, 2.3 + robot_.sensor_height); }

  map::RobotConfig robot_;
  world::GroundTruth truth_;
  world::FloorAnalysis floor_;
  map::OccupancyMap map_;
};

TEST_F(StoreyPicturesTest, EachStoreysTruthShowsItsOwnFloorAndObstacles) {
  ASSERT_EQ(floor_.storeys.size(), 2u);
  const io::RgbImage floor = truthRaster(truth_, floor_, 0);
  const io::RgbImage deck = truthRaster(truth_, floor_, 1);
  const io::RgbImage columns = truthRaster(truth_, floor_);
  // The crate stands on the floor under the deck; the car stands on the deck above the floor.
  EXPECT_EQ(pixel(floor, 15.0, 4.0), kObstacle);
  EXPECT_EQ(pixel(deck, 15.0, 4.0), kReachable);
  EXPECT_EQ(pixel(floor, 10.0, 2.9), kReachable);
  EXPECT_EQ(pixel(deck, 10.0, 2.9), kObstacle);
  // The per-column view marks a column reachable where any storey's floor is: the crate under
  // the deck vanishes from it, which is why a world of several storeys gets a view per storey.
  EXPECT_EQ(pixel(columns, 15.0, 4.0), kReachable);
  EXPECT_EQ(pixel(columns, 10.0, 2.9), kReachable);
  // The ramp's well: the deck has no floor there.
  EXPECT_NE(pixel(deck, 10.0, 7.6), kReachable);
}

TEST_F(StoreyPicturesTest, EachStoreysMapIsTheSlabAtItsOwnSensorHeight) {
  // The deck's storey known from its slab up, the floor below unknown.
  world::observeGroundTruth(truth_, Aabb{Vec3(-0.5, -0.5, 2.0), Vec3(24.5, 10.5, 4.5)}, map_);
  EXPECT_EQ(pixel(mapRaster(truth_, floor_, map_, robot_, 1), 6.05, 5.05), kFree);
  EXPECT_EQ(pixel(mapRaster(truth_, floor_, map_, robot_, 0), 6.05, 5.05), kUnknown);
  EXPECT_EQ(pixel(mapRaster(truth_, floor_, map_, robot_), 6.05, 5.05), kUnknown);
  // The floor's storey known up to the deck's underside, the deck unknown.
  map::OccupancyMap below(map::MapConfig(), map_.frameOrigin());
  world::observeGroundTruth(truth_, Aabb{Vec3(-0.5, -0.5, -0.5), Vec3(24.5, 10.5, 1.9)}, below);
  EXPECT_EQ(pixel(mapRaster(truth_, floor_, below, robot_, 0), 6.05, 5.05), kFree);
  EXPECT_EQ(pixel(mapRaster(truth_, floor_, below, robot_, 1), 6.05, 5.05), kUnknown);
  // A storey the world does not have is the per-column view, not an out-of-range read.
  EXPECT_EQ(mapRaster(truth_, floor_, below, robot_, 7).rgb,
            mapRaster(truth_, floor_, below, robot_).rgb);
}

TEST_F(StoreyPicturesTest, TrajectorySamplesCarryTheStoreyTheyStandOn) {
  ExploreResult r;
  r.trajectory.push_back({0.0, onFloor(6.05, 5.05), 0.0, Stage::kStartup});
  r.trajectory.push_back({1.0, onDeck(6.05, 5.05), 0.0, Stage::kLocal});
  r.trajectory.push_back({2.0, Vec3(40.0, 5.0, 1.0), 0.0, Stage::kLocal});  // outside the world
  // Between the storeys: no floor cell within the layer gap of a ground at 1.25 m.
  r.trajectory.push_back({3.0, Vec3(6.05, 5.05, 1.25 + robot_.sensor_height), 0.0, Stage::kLocal});
  const std::vector<int> storeys = sampleStoreys(truth_, floor_, robot_, r);
  EXPECT_EQ(storeys, (std::vector<int>{0, 1, -1, -1}));
  std::istringstream csv(trajectoryCsv(r, storeys));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,x,y,z,yaw,stage,storey");
  std::getline(csv, line);
  EXPECT_EQ(line.substr(line.rfind(',')), ",0");
  std::getline(csv, line);
  EXPECT_EQ(line.substr(line.rfind(',')), ",1");
  // One storey: no storey column.
  EXPECT_EQ(trajectoryCsv(r).substr(0, trajectoryCsv(r).find('\n')), "t_s,x,y,z,yaw,stage");
}

class StoreySnapshotTest : public StoreyPicturesTest {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / "gg_storey_snapshot";
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> lines(const std::string& name) const {
    std::ifstream f(dir_ / name);
    std::vector<std::string> out;
    for (std::string l; std::getline(f, l);) out.push_back(l);
    return out;
  }
  fs::path dir_;
};

TEST_F(StoreySnapshotTest, ASnapshotShowsTheRobotsStoreyAndWritesEveryStoreysMap) {
  world::observeGroundTruth(truth_, Aabb{Vec3(-0.5, -0.5, 2.0), Vec3(24.5, 10.5, 4.5)}, map_);
  // The robot on the deck; one node beside it, one on the floor below (an edge down a ramp's
  // side would never be kept, but the snapshot must say where each point lies whatever the tree).
  ExplorationTree tree;
  tree.nodes = {
      {onDeck(6.05, 5.05), -1, 0.0}, {onDeck(7.05, 5.05), 0, 1.0}, {onFloor(6.05, 4.05), 0, 3.0}};
  tree.edges = {{0, 1}, {0, 2}};
  tree.failures = {{onDeck(8.05, 5.05), PointLabel::kOccupied, 1, 0.5},
                   {onFloor(5.05, 4.05), PointLabel::kUnknown, 2, 0.5}};
  IterationRecord rec;
  rec.iteration = 3;
  gain::RankingResult ranking;
  hull::LabeledPolygon hull;
  const std::vector<double> gains(3, 0.0);
  const SnapshotView view{rec,          onDeck(6.05, 5.05),
                          0.0,          tree,
                          ranking,      hull,
                          Vec3::Zero(), gains,
                          gains,        Aabb{Vec3(0, 0, 0), Vec3(12, 10, 4)},
                          map_,         1.2};
  writeSnapshot(dir_.string(), view, truth_, floor_, robot_, "graph");

  const std::vector<std::string> js = lines("snapshot.json");
  ASSERT_EQ(js.size(), 1u);
  EXPECT_NE(js[0].find("\"storey\": 1, \"storeys\": 2"), std::string::npos) << js[0];
  const std::vector<std::string> nodes = lines("nodes.csv");
  ASSERT_EQ(nodes.size(), 4u);
  EXPECT_EQ(nodes[0], "node,x,y,z,parent,graph_gain_m3,unknown_gain_m3,score,storey");
  EXPECT_EQ(nodes[1].substr(nodes[1].rfind(',')), ",1");
  EXPECT_EQ(nodes[2].substr(nodes[2].rfind(',')), ",1");
  EXPECT_EQ(nodes[3].substr(nodes[3].rfind(',')), ",0");
  // The hull holds the points within 1.2 m of the root's height: the deck's.
  const std::vector<std::string> vch = lines("vch.csv");
  ASSERT_EQ(vch.size(), 6u);
  EXPECT_EQ(vch[0], "x,y,label,carried,in_band");
  const std::vector<char> in_band = {vch[1].back(), vch[2].back(), vch[3].back(), vch[4].back(),
                                     vch[5].back()};
  EXPECT_EQ(in_band, (std::vector<char>{'1', '1', '0', '1', '0'}));
  // map.png is the deck's map (its storey's slab is known), as map_storey_1.png is.
  const auto bytes = [this](const std::string& name) {
    std::ifstream f(dir_ / name, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
  };
  ASSERT_TRUE(fs::exists(dir_ / "map_storey_0.png"));
  ASSERT_TRUE(fs::exists(dir_ / "map_storey_1.png"));
  EXPECT_EQ(bytes("map.png"), bytes("map_storey_1.png"));
  EXPECT_NE(bytes("map.png"), bytes("map_storey_0.png"));
}

}  // namespace
}  // namespace gg::explore
