#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gg/hull/hull_input.h"

namespace gg::hull {
namespace {

using L = PointLabel;

HullPoint pt(double x, double y, PointLabel l) { return {Vec2(x, y), l}; }

TEST(CollectHullPointsTest, NodesThenFailuresProjectedToTwoD) {
  ExplorationTree tree;
  tree.nodes.push_back({Vec3(1, 2, 0.75), -1, 0.0});
  tree.nodes.push_back({Vec3(3, 4, 0.9), 0, 2.0});
  tree.failures.push_back({Vec3(5, 6, 0.7), L::kUnknown, 1, 0.5});
  tree.failures.push_back({Vec3(7, 8, 0.7), L::kBeyondWindow, 0, 1.0});
  const std::vector<HullPoint> p = collectHullPoints(tree);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].position, Vec2(1, 2));
  EXPECT_EQ(p[0].label, L::kSuccessful);
  EXPECT_EQ(p[1].label, L::kSuccessful);
  EXPECT_EQ(p[2].position, Vec2(5, 6));
  EXPECT_EQ(p[2].label, L::kUnknown);
  EXPECT_EQ(p[3].label, L::kBeyondWindow);
}

TEST(CollectHullPointsTest, TheStoreyBandKeepsThePointsOfTheRootsStorey) {
  ExplorationTree tree;
  tree.nodes.push_back({Vec3(9, 9, 0.75), -1, 0.0});
  tree.root = 1;
  tree.nodes.push_back({Vec3(1, 2, 3.55), 0, 2.0});  // the root, on a deck 2.8 m up
  tree.nodes.push_back({Vec3(3, 4, 2.45), 1, 1.0});  // up the ramp, 1.1 m below the root
  tree.failures.push_back({Vec3(5, 6, 3.6), L::kUnknown, 1, 0.5});
  tree.failures.push_back({Vec3(7, 8, 0.7), L::kOccupied, 0, 1.0});  // the deck below
  const std::vector<HullPoint> p = collectHullPoints(tree, 1.2);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].position, Vec2(1, 2));
  EXPECT_EQ(p[1].position, Vec2(3, 4));
  EXPECT_EQ(p[2].position, Vec2(5, 6));
  EXPECT_EQ(collectHullPoints(tree, 0.0).size(), 5u);
  EXPECT_EQ(collectHullPoints(tree, 1.05).size(), 2u);
}

TEST(DownsampleTest, HighestPrecedenceLabelWinsTheCell) {
  const HullConfig c;  // occupied > beyond-window > unknown > successful, 0.5 m cells
  const std::vector<HullPoint> in = {pt(0.1, 0.1, L::kSuccessful), pt(0.2, 0.3, L::kUnknown),
                                     pt(0.4, 0.2, L::kOccupied), pt(0.3, 0.4, L::kBeyondWindow)};
  const std::vector<HullPoint> out = downsample(in, c);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].label, L::kOccupied);
  // The representative is a real input point, not a cell centre or a centroid.
  EXPECT_EQ(out[0].position, Vec2(0.4, 0.2));
}

TEST(DownsampleTest, ConfigurablePrecedence) {
  HullConfig c;
  c.label_precedence = {L::kSuccessful, L::kUnknown, L::kBeyondWindow, L::kOccupied};
  const std::vector<HullPoint> in = {pt(0.4, 0.2, L::kOccupied), pt(0.1, 0.1, L::kSuccessful),
                                     pt(0.2, 0.3, L::kUnknown)};
  const std::vector<HullPoint> out = downsample(in, c);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].label, L::kSuccessful);
  EXPECT_EQ(out[0].position, Vec2(0.1, 0.1));
}

TEST(DownsampleTest, LabelsAreNeverAveraged) {
  // PCL's VoxelGrid would average successful (0) and occupied (1) into something in between.
  const HullConfig c;
  for (int k = 0; k < 20; ++k) {
    std::vector<HullPoint> in;
    for (int i = 0; i < 10; ++i) in.push_back(pt(0.01 * i, 0.02 * k, L::kSuccessful));
    in.push_back(pt(0.3, 0.3, k % 2 ? L::kOccupied : L::kUnknown));
    const std::vector<HullPoint> out = downsample(in, c);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].label, k % 2 ? L::kOccupied : L::kUnknown);
  }
}

TEST(DownsampleTest, TiesBrokenBySmallestPositionIndependentOfOrder) {
  const HullConfig c;
  std::vector<HullPoint> in = {pt(0.3, 0.1, L::kOccupied), pt(0.2, 0.4, L::kOccupied),
                               pt(0.2, 0.3, L::kOccupied), pt(0.1, 0.1, L::kSuccessful)};
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    std::shuffle(in.begin(), in.end(), rng);
    const std::vector<HullPoint> out = downsample(in, c);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].position, Vec2(0.2, 0.3));
  }
}

TEST(DownsampleTest, CellsAlignWithTheOriginAndHandleNegatives) {
  const HullConfig c;
  // -0.1 is in cell -1, 0.1 in cell 0, 0.49 still in cell 0, 0.5 in cell 1.
  const std::vector<HullPoint> in = {pt(-0.1, 0.1, L::kSuccessful), pt(0.1, 0.1, L::kSuccessful),
                                     pt(0.49, 0.1, L::kSuccessful), pt(0.5, 0.1, L::kSuccessful)};
  const std::vector<HullPoint> out = downsample(in, c);
  ASSERT_EQ(out.size(), 3u);
  // Sorted by cell.
  EXPECT_EQ(out[0].position, Vec2(-0.1, 0.1));
  EXPECT_EQ(out[1].position, Vec2(0.1, 0.1));
  EXPECT_EQ(out[2].position, Vec2(0.5, 0.1));
}

TEST(DownsampleTest, ZeroCellKeepsUsablePointsInOrder) {
  HullConfig c;
  c.downsample_cell = 0.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<HullPoint> in = {pt(2, 0, L::kSuccessful), pt(nan, 0, L::kOccupied),
                                     pt(1, 0, L::kUnknown), pt(2e6, 0, L::kOccupied)};
  const std::vector<HullPoint> out = downsample(in, c);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].position, Vec2(2, 0));
  EXPECT_EQ(out[1].position, Vec2(1, 0));
}

TEST(DownsampleTest, SkipsNonFiniteAndFarPoints) {
  const HullConfig c;
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<HullPoint> in = {pt(inf, 0, L::kOccupied), pt(0, -inf, L::kOccupied),
                                     pt(1e6, -1e6, L::kSuccessful), pt(1e6 + 1, 0, L::kOccupied)};
  const std::vector<HullPoint> out = downsample(in, c);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].position, Vec2(1e6, -1e6));
}

TEST(SnapSitesTest, RoundsToMillimetresSortsAndMergesByPrecedence) {
  const std::vector<HullPoint> in = {pt(1.0004, 2.0, L::kSuccessful), pt(0.0, 0.0, L::kUnknown),
                                     pt(1.0, 1.9996, L::kOccupied),
                                     pt(-0.0005, 0.0, L::kSuccessful), pt(1.0, 2.0, L::kUnknown)};
  const HullSites s = snapSites(in, HullConfig().label_precedence);
  ASSERT_EQ(s.points.size(), 3u);
  // -0.0005 rounds half away from zero to -1 mm.
  EXPECT_EQ(s.points[0], (SitePoint{-1, 0}));
  EXPECT_EQ(s.labels[0], L::kSuccessful);
  EXPECT_EQ(s.points[1], (SitePoint{0, 0}));
  EXPECT_EQ(s.labels[1], L::kUnknown);
  EXPECT_EQ(s.points[2], (SitePoint{1000, 2000}));
  EXPECT_EQ(s.labels[2], L::kOccupied);
}

TEST(SnapSitesTest, MillimetreRoundTripIsExact) {
  for (std::int32_t v : {0, 1, -1, 999, 1500, -123456789, 1000000000, -1000000000}) {
    EXPECT_EQ(snapToMillimetres(toMetres(v)), v);
  }
  EXPECT_EQ(toMetres(1500), 1.5);
}

}  // namespace
}  // namespace gg::hull
