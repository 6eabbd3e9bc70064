#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/hull/hull_config.h"

namespace gg::hull {
namespace {

TEST(HullConfigTest, DefaultsAreTwiceTheRobotDiameterAndValid) {
  const HullConfig c;
  EXPECT_DOUBLE_EQ(c.downsample_cell, 0.5);
  EXPECT_DOUBLE_EQ(c.max_edge_length, 1.2);
  EXPECT_DOUBLE_EQ(c.narrow_gap_length, 1.2);
  EXPECT_EQ(c.narrow_gap_measure, NarrowGapMeasure::kOpening);
  const LabelPrecedence expected = {PointLabel::kOccupied, PointLabel::kBeyondWindow,
                                    PointLabel::kUnknown, PointLabel::kSuccessful};
  EXPECT_EQ(c.label_precedence, expected);
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(HullConfig::forRobotSize(0.6), c);
}

TEST(HullConfigTest, ForRobotSizeScalesBothLengths) {
  const HullConfig c = HullConfig::forRobotSize(0.8);
  EXPECT_DOUBLE_EQ(c.max_edge_length, 1.6);
  EXPECT_DOUBLE_EQ(c.narrow_gap_length, 1.6);
  EXPECT_NE(c, HullConfig());
}

TEST(HullConfigTest, RejectsBadValuesNamingTheKey) {
  HullConfig c;
  c.max_edge_length = -1.0;
  try {
    c.validate();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hull.max_edge_length"), std::string::npos) << e.what();
  }
  c = HullConfig();
  c.downsample_cell = std::nan("");
  EXPECT_THROW(c.validate(), ConfigError);
  c = HullConfig();
  c.downsample_cell = 1e-4;  // finer than the millimetre snapping
  EXPECT_THROW(c.validate(), ConfigError);
  c = HullConfig();
  c.narrow_gap_length = -0.1;
  EXPECT_THROW(c.validate(), ConfigError);
  c = HullConfig();
  c.max_edge_length = 2e6;
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(HullConfigTest, NarrowGapMeasureParsesStrictlyAndTakesPartInEquality) {
  EXPECT_EQ(parseNarrowGapMeasure("opening"), NarrowGapMeasure::kOpening);
  EXPECT_EQ(parseNarrowGapMeasure("chain"), NarrowGapMeasure::kChain);
  EXPECT_STREQ(toString(NarrowGapMeasure::kOpening), "opening");
  EXPECT_STREQ(toString(NarrowGapMeasure::kChain), "chain");
  for (const char* bad : {"Opening", "", "perimeter", "chain "}) {
    try {
      parseNarrowGapMeasure(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("hull.narrow_gap_measure"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("opening, chain"), std::string::npos);
    }
  }
  HullConfig c;
  c.narrow_gap_measure = NarrowGapMeasure::kChain;
  EXPECT_NE(c, HullConfig());
  EXPECT_NO_THROW(c.validate());
  c.narrow_gap_measure = static_cast<NarrowGapMeasure>(5);
  try {
    c.validate();
    ADD_FAILURE() << "accepted a measure outside the enum";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hull: narrow_gap_measure"), std::string::npos);
  }
}

TEST(HullConfigTest, ZeroCellAndZeroGapAreValidSwitches) {
  HullConfig c;
  c.downsample_cell = 0.0;
  c.narrow_gap_length = 0.0;
  EXPECT_NO_THROW(c.validate());
}

TEST(HullConfigTest, PrecedenceMustBeAPermutation) {
  HullConfig c;
  c.label_precedence = {PointLabel::kOccupied, PointLabel::kOccupied, PointLabel::kUnknown,
                        PointLabel::kSuccessful};
  EXPECT_THROW(c.validate(), ConfigError);
  c.label_precedence[1] = static_cast<PointLabel>(7);
  EXPECT_THROW(c.validate(), ConfigError);
  c.label_precedence = {PointLabel::kSuccessful, PointLabel::kUnknown, PointLabel::kBeyondWindow,
                        PointLabel::kOccupied};
  EXPECT_NO_THROW(c.validate());
}

TEST(HullConfigTest, RanksFollowPrecedence) {
  const auto r = precedenceRanks(HullConfig().label_precedence);
  EXPECT_EQ(labelRank(r, PointLabel::kOccupied), 3);
  EXPECT_EQ(labelRank(r, PointLabel::kBeyondWindow), 2);
  EXPECT_EQ(labelRank(r, PointLabel::kUnknown), 1);
  EXPECT_EQ(labelRank(r, PointLabel::kSuccessful), 0);
  EXPECT_EQ(labelRank(r, static_cast<PointLabel>(9)), -1);
}

}  // namespace
}  // namespace gg::hull
