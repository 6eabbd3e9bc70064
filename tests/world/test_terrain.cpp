// Uneven ground for open worlds (floor.slope, floor.noise): the floor and what stands on it follow
// the terrain, the reachable floor crosses it, and bad settings name their key.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/validation_message.h"
#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/config/world_loader.h"
#include "gg/world/reachability.h"
#include "gg/world/terrain.h"
#include "gg/world/world_builder.h"
#include "gg/world/world_spec.h"

namespace gg::world {
namespace {

// A 12 m x 12 m field at 0.1 m whose floor top is at 0.35 m (an odd height), a pillar on it.
WorldSpec field(const TerrainSpec& terrain) {
  WorldSpec s;
  s.name = "field";
  s.resolution = 0.1;
  s.bounds = {Vec3(-6.0, -6.0, -1.0), Vec3(6.0, 6.0, 4.0)};
  s.start = {0.0, 0.0, 0.0};
  s.floor_height = 0.35;
  s.terrain = terrain;
  s.cylinders.push_back({Vec2(3.05, 3.05), 0.3, 1.5, {}});
  return s;
}

// Top of the highest occupied cell of the column at (x, y) below z_max.
double columnTop(const GroundTruth& t, double x, double y, double z_max) {
  const DenseGrid& g = t.grid();
  for (double z = z_max; z > g.bounds().min.z(); z -= g.resolution()) {
    const auto l = g.localIndex(Vec3(x, y, z));
    if (l && g.at(*l) == CellState::kOccupied) return g.cellMin(*l).z() + g.resolution();
  }
  return std::nan("");
}

TEST(TerrainTest, TheFloorFollowsTheSlopeAndNoiseInWholeCells) {
  TerrainSpec terrain;
  terrain.slope = Vec2(0.05, -0.02);
  terrain.noise_amplitude = 0.08;
  terrain.noise_spacing = 1.5;
  terrain.noise_seed = 9;
  const GroundTruth t = buildWorld(field(terrain));
  const TerrainHeight height(terrain, Vec2(-6.0, -6.0), Vec2(12.0, 12.0));
  // The flat floor's top in cells (a 0.35 m floor fills the cell up to 0.4 m).
  const double flat = columnTop(buildWorld(field(TerrainSpec())), 0.05, 0.05, 3.0);
  EXPECT_NEAR(flat, 0.4, 1e-9);
  for (const Vec2& p :
       {Vec2(-5.55, -5.55), Vec2(0.05, 0.05), Vec2(4.45, -2.35), Vec2(-3.15, 5.25)}) {
    const double expected = flat + std::round(height(p.x(), p.y()) / 0.1) * 0.1;
    EXPECT_NEAR(columnTop(t, p.x(), p.y(), 3.0), expected, 1e-9) << p.transpose();
  }
  // The lattice is the seed's: the same seed gives the same ground, another seed another.
  const TerrainHeight again(terrain, Vec2(-6.0, -6.0), Vec2(12.0, 12.0));
  terrain.noise_seed = 10;
  const TerrainHeight other(terrain, Vec2(-6.0, -6.0), Vec2(12.0, 12.0));
  EXPECT_EQ(height(1.3, 2.7), again(1.3, 2.7));
  EXPECT_NE(height(1.3, 2.7), other(1.3, 2.7));
  // The noise is there: around the slope it spans most of its amplitude along a line, and it is
  // continuous (bilinear): 1 cm apart, the ground differs by far less than the amplitude.
  double lo = 1.0, hi = -1.0, jump = 0.0;
  for (double x = -6.0; x <= 6.0; x += 0.01) {
    const double n = height(x, 1.0) - Vec2(0.05, -0.02).dot(Vec2(x + 6.0, 7.0));
    lo = std::min(lo, n);
    hi = std::max(hi, n);
    jump = std::max(jump, std::abs(height(x + 0.01, 1.0) - height(x, 1.0)));
  }
  EXPECT_GT(hi - lo, 0.08);
  EXPECT_LT(jump, 0.02);
}

TEST(TerrainTest, PrimitivesStandOnTheTerrainAndTheFloorIsReachableAcrossIt) {
  TerrainSpec terrain;
  terrain.slope = Vec2(0.04, 0.0);  // 2.3 degrees, 0.48 m across the field
  terrain.noise_amplitude = 0.04;
  const GroundTruth t = buildWorld(field(terrain));
  // The pillar's base is the ground beside it, its top 1.5 m above.
  const double ground = columnTop(t, 3.05, 2.45, 3.0);
  EXPECT_NEAR(columnTop(t, 3.05, 3.05, 3.9), ground + 1.5, 0.1 + 1e-9);
  const FloorAnalysis f = analyzeFloor(t, map::RobotConfig());
  // The start's ground is the terrain's there; the whole field minus the pillar is reachable.
  EXPECT_NEAR(f.start_ground_z, columnTop(t, 0.05, 0.05, 3.0), 0.1 + 1e-9);
  EXPECT_GT(f.reachable_area_m2, 0.95 * 11.0 * 11.0);
  const FloorAnalysis flat = analyzeFloor(buildWorld(field(TerrainSpec())), map::RobotConfig());
  EXPECT_NEAR(f.reachable_area_m2, flat.reachable_area_m2, 0.02 * flat.reachable_area_m2);
}

TEST(TerrainTest, BadTerrainSettingsNameTheKey) {
  const auto message = [](const WorldSpec& v) { return test::validationMessage(v); };
  TerrainSpec t;
  t.slope = Vec2(0.8, 0.0);
  EXPECT_NE(message(field(t)).find("floor.slope"), std::string::npos);
  t = TerrainSpec();
  t.noise_amplitude = -0.1;
  EXPECT_NE(message(field(t)).find("floor.noise.amplitude"), std::string::npos);
  t = TerrainSpec();
  t.slope = Vec2(0.3, 0.3);  // 7.2 m of rise in a box 4 m high above the floor
  EXPECT_NE(message(field(t)).find("bounds.max.z"), std::string::npos) << message(field(t));
  // A world from a file brings its own ground.
  const std::filesystem::path dir0 = std::filesystem::temp_directory_path() / "gg_test_terrain";
  std::filesystem::create_directories(dir0);
  const std::string with_source = (dir0 / "s.yaml").string();
  std::ofstream(with_source) << "start: {x: 2, y: 2}\nsource: {file: x.bt}\n"
                             << "floor: {slope: [0.01, 0.0]}\n";
  try {
    config::loadWorldSpec(with_source);
    ADD_FAILURE() << "a source world with a slope";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("floor.slope"), std::string::npos) << e.what();
  }
  // In YAML: a misspelt noise key and a wrong seed type name the file and the key.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gg_test_terrain";
  std::filesystem::create_directories(dir);
  for (const auto& [noise, key] :
       {std::pair<std::string, std::string>{"{amplitud: 0.1}", "amplitud"},
        {"{seed: x}", "seed"}}) {
    const std::string path = (dir / "t.yaml").string();
    std::ofstream(path) << "bounds: {min: [0, 0, -1], max: [5, 5, 3]}\nstart: {x: 2, y: 2}\n"
                        << "floor: {slope: [0.01, 0.0], noise: " << noise << "}\n";
    try {
      config::loadWorldSpec(path);
      ADD_FAILURE() << noise;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("t.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace gg::world
