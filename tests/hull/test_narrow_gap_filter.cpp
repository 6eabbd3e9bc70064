#include <cmath>
#include <random>
#include <vector>

#include "support/hull_checks.h"
#include <gtest/gtest.h>

#include "gg/hull/narrow_gap_filter.h"

namespace gg::hull {
namespace {

using L = PointLabel;
using Flags = std::vector<std::uint8_t>;

LabeledPolygon poly(const std::vector<Vec2>& v, const std::vector<PointLabel>& l) {
  LabeledPolygon p;
  p.vertices = v;
  p.labels = l;
  return p;
}

Flags filtered(LabeledPolygon p, double gap) {
  filterNarrowGaps(p, gap);
  return p.blocked;
}

// A doorway along y = 0 between occupied vertices at x = 0 and x = door, closed by a far wall.
LabeledPolygon doorway(double door, PointLabel middle) {
  return poly({Vec2(0, 0), Vec2(0.5 * door, 0), Vec2(door, 0), Vec2(door, 5), Vec2(0, 5)},
              {L::kOccupied, middle, L::kOccupied, L::kOccupied, L::kOccupied});
}

TEST(NarrowGapFilterTest, NarrowDoorwayIsBlockedWideOneIsNot) {
  EXPECT_EQ(filtered(doorway(0.8, L::kSuccessful), 1.2), (Flags{0, 1, 0, 0, 0}));
  EXPECT_EQ(filtered(doorway(0.8, L::kUnknown), 1.2), (Flags{0, 1, 0, 0, 0}));
  EXPECT_EQ(filtered(doorway(2.0, L::kSuccessful), 1.2), (Flags{0, 0, 0, 0, 0}));
}

TEST(NarrowGapFilterTest, RunLengthIsTheChainBetweenItsDelimiters) {
  // The run is one vertex, so its own extent is 0; what counts is the 1.2 m between the two
  // occupied vertices around it, which is not strictly below 1.2 m.
  EXPECT_EQ(filtered(doorway(1.2, L::kSuccessful), 1.2), (Flags{0, 0, 0, 0, 0}));
  EXPECT_EQ(filtered(doorway(1.2, L::kSuccessful), 1.2000001), (Flags{0, 1, 0, 0, 0}));
}

TEST(NarrowGapFilterTest, OccupiedAndBeyondWindowDelimitRuns) {
  LabeledPolygon p = doorway(0.8, L::kSuccessful);
  p.labels[0] = L::kBeyondWindow;
  EXPECT_EQ(filtered(p, 1.2), (Flags{0, 1, 0, 0, 0}));
  p.labels[1] = L::kBeyondWindow;  // no passable vertex left
  EXPECT_EQ(filtered(p, 1.2), (Flags{0, 0, 0, 0, 0}));
}

TEST(NarrowGapFilterTest, RunsWrapAroundIndexZero) {
  const LabeledPolygon p =
      poly({Vec2(0, 0), Vec2(0.2, 0), Vec2(0.3, 0.2), Vec2(0.1, 0.3), Vec2(-0.1, 0.2)},
           {L::kSuccessful, L::kUnknown, L::kOccupied, L::kOccupied, L::kSuccessful});
  // The run is 4, 0, 1; its chain v3 → v4 → v0 → v1 → v2 is about 0.87 m.
  EXPECT_EQ(filtered(p, 1.2), (Flags{1, 1, 0, 0, 1}));
  EXPECT_EQ(filtered(p, 0.5), (Flags{0, 0, 0, 0, 0}));
}

TEST(NarrowGapFilterTest, AllPassablePolygonIsOneRunMeasuredByItsPerimeter) {
  const LabeledPolygon p = poly({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)},
                                {L::kSuccessful, L::kUnknown, L::kSuccessful, L::kSuccessful});
  EXPECT_EQ(filtered(p, 4.0), (Flags{0, 0, 0, 0}));  // perimeter 4 is not < 4
  EXPECT_EQ(filtered(p, 4.5), (Flags{1, 1, 1, 1}));
}

TEST(NarrowGapFilterTest, SingleDelimiterRunGoesAllTheWayAround) {
  const LabeledPolygon p = poly({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)},
                                {L::kOccupied, L::kSuccessful, L::kSuccessful, L::kSuccessful});
  EXPECT_EQ(filtered(p, 1.2), (Flags{0, 0, 0, 0}));
  EXPECT_EQ(filtered(p, 4.5), (Flags{0, 1, 1, 1}));
}

TEST(NarrowGapFilterTest, VerticesAndLabelsAreUntouchedAndOldFlagsReplaced) {
  LabeledPolygon p = doorway(0.8, L::kSuccessful);
  p.blocked = {1, 0, 1, 1, 1};
  const LabeledPolygon before = p;
  filterNarrowGaps(p, 1.2);
  EXPECT_EQ(p.vertices, before.vertices);
  EXPECT_EQ(p.labels, before.labels);
  EXPECT_EQ(p.blocked, (Flags{0, 1, 0, 0, 0}));
  EXPECT_TRUE(p.passable(3) == false && p.passable(1) == false);
}

TEST(NarrowGapFilterTest, ZeroLengthBlocksNothing) {
  EXPECT_EQ(filtered(doorway(0.1, L::kSuccessful), 0.0), (Flags{0, 0, 0, 0, 0}));
}

TEST(NarrowGapFilterTest, DegeneratePolygonsFollowTheCyclicRule) {
  EXPECT_TRUE(filtered(LabeledPolygon(), 1.2).empty());
  EXPECT_EQ(filtered(poly({Vec2(1, 1)}, {L::kSuccessful}), 1.2), (Flags{1}));
  EXPECT_EQ(filtered(poly({Vec2(1, 1)}, {L::kOccupied}), 1.2), (Flags{0}));
  // A segment's perimeter is twice its length.
  EXPECT_EQ(filtered(poly({Vec2(0, 0), Vec2(0.5, 0)}, {L::kSuccessful, L::kUnknown}), 1.2),
            (Flags{1, 1}));
  EXPECT_EQ(filtered(poly({Vec2(0, 0), Vec2(1, 0)}, {L::kSuccessful, L::kUnknown}), 1.2),
            (Flags{0, 0}));
  EXPECT_EQ(filtered(poly({Vec2(0, 0), Vec2(0.5, 0)}, {L::kOccupied, L::kUnknown}), 1.2),
            (Flags{0, 1}));
}

TEST(NarrowGapFilterTest, MatchesTheNaiveRuleOnRandomPolygons) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> r(0.05, 1.0);
  // Biased towards passable labels so that long runs occur.
  const L table[] = {L::kSuccessful,   L::kOccupied,   L::kUnknown,
                     L::kBeyondWindow, L::kSuccessful, L::kUnknown};
  std::uniform_int_distribution<int> label(0, 5);
  std::uniform_int_distribution<int> size(1, 30);
  for (int trial = 0; trial < 2000; ++trial) {
    LabeledPolygon p;
    const int n = size(rng);
    for (int i = 0; i < n; ++i) {
      // A star-shaped polygon; only edge lengths matter to the filter.
      const double a = 6.283185307179586 * i / n;
      const double rad = r(rng);
      p.vertices.emplace_back(rad * std::cos(a), rad * std::sin(a));
      p.labels.push_back(table[label(rng)]);
    }
    const double gap = 3.0 * r(rng);
    const Flags expected = test::naiveNarrowGapFlags(p.vertices, p.labels, gap);
    EXPECT_EQ(filtered(p, gap), expected) << "trial " << trial;
  }
}

}  // namespace
}  // namespace gg::hull
