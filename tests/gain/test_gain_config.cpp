#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/gain/gain_config.h"
#include "gg/gain/gain_factory.h"

namespace gg::gain {
namespace {

std::string error(const GainConfig& c) {
  try {
    c.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GainConfigTest, DefaultsAreDsvpIndoorAndValid) {
  const GainConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.method, GainMethod::kGraph);
  EXPECT_EQ(c.range_m, 5.0);
  EXPECT_EQ(c.slab_below_m, 0.4);
  EXPECT_EQ(c.min_effective_gain, 10.0);
  EXPECT_EQ(c.ranking.min_gain_range_m, 3.0);
  EXPECT_EQ(c.crossing_rule, CrossingRule::kNearest);
  EXPECT_EQ(c.edge_passability, EdgePassability::kBoth);
  EXPECT_TRUE(c == GainConfig());
}

TEST(GainConfigTest, ErrorsNameTheKey) {
  GainConfig c;
  c.range_m = -1.0;
  EXPECT_NE(error(c).find("gain.range_m"), std::string::npos);
  c = GainConfig();
  c.cell_size_m = 0.2505;
  EXPECT_NE(error(c).find("cell_size_m"), std::string::npos);
  c = GainConfig();
  c.vertical_fov_deg = NAN;
  EXPECT_NE(error(c).find("gain.vertical_fov_deg"), std::string::npos);
  c = GainConfig();
  c.ranking.dtw_log_floor = 0.0;
  EXPECT_NE(error(c).find("gain.ranking.dtw_log_floor"), std::string::npos);
  c = GainConfig();
  c.window_half_extent_m.y() = 0.0;
  EXPECT_NE(error(c).find("window_half_extent_m.y"), std::string::npos);
  c = GainConfig();
  c.crossing_rule = static_cast<CrossingRule>(7);
  EXPECT_NE(error(c).find("crossing_rule"), std::string::npos);
}

TEST(GainConfigTest, TheSettingsBeyondThePaperAreCheckedAndNamed) {
  GainConfig c;
  EXPECT_EQ(c.known_cell_weight, 1.0);  // the paper
  EXPECT_FALSE(c.beyond_window_passable);
  EXPECT_EQ(c.hull_wall_radius_m, 0.0);
  c.known_cell_weight = 1.5;
  EXPECT_NE(error(c).find("known_cell_weight"), std::string::npos) << error(c);
  c.known_cell_weight = std::nan("");
  EXPECT_NE(error(c).find("known_cell_weight"), std::string::npos) << error(c);
  c.known_cell_weight = 0.25;
  EXPECT_EQ(error(c), "");
  c.clip_to_window = false;  // the known cells are read over the window
  EXPECT_NE(error(c).find("clip_to_window"), std::string::npos) << error(c);
  c = GainConfig();
  c.hull_wall_radius_m = -1.0;
  EXPECT_NE(error(c).find("hull_wall_radius_m"), std::string::npos) << error(c);
  c.hull_wall_radius_m = 1.0;
  c.clip_to_window = false;
  EXPECT_NE(error(c).find("clip_to_window"), std::string::npos) << error(c);
  // Each takes part in equality, so a changed setting is a changed config.
  GainConfig a, b;
  b.beyond_window_passable = true;
  EXPECT_FALSE(a == b);
  b = GainConfig();
  b.hull_wall_radius_m = 0.5;
  EXPECT_FALSE(a == b);
  b = GainConfig();
  b.known_cell_weight = 0.5;
  EXPECT_FALSE(a == b);
}

TEST(GainConfigTest, NamesRoundTrip) {
  for (const GainMethod m : {GainMethod::kGraph, GainMethod::kUnknown}) {
    EXPECT_EQ(parseGainMethod(toString(m)), m);
  }
  for (const CrossingRule r :
       {CrossingRule::kNearest, CrossingRule::kFirstInOrder, CrossingRule::kAny}) {
    EXPECT_EQ(parseCrossingRule(toString(r)), r);
  }
  for (const EdgePassability p : {EdgePassability::kBoth, EdgePassability::kAtLeastOne}) {
    EXPECT_EQ(parseEdgePassability(toString(p)), p);
  }
  EXPECT_THROW(parseGainMethod("volumetric"), ConfigError);
  EXPECT_THROW(parseCrossingRule("first"), ConfigError);
  EXPECT_THROW(parseEdgePassability("one"), ConfigError);
}

TEST(GainFactoryTest, MethodSelectsTheEvaluator) {
  map::OccupancyMap m{map::MapConfig()};
  GainConfig c;
  EXPECT_STREQ(makeGainEvaluator(m, c)->name(), "graph");
  c.method = GainMethod::kUnknown;
  EXPECT_STREQ(makeGainEvaluator(m, c)->name(), "unknown");
  c.range_m = 0.0;
  EXPECT_THROW(makeGainEvaluator(m, c), ConfigError);
}

}  // namespace
}  // namespace gg::gain
