#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "support/hull_checks.h"
#include <gtest/gtest.h>

#include "gg/hull/narrow_gap_filter.h"

namespace gg::hull {
namespace {

using L = PointLabel;
using Flags = std::vector<std::uint8_t>;
constexpr NarrowGapMeasure kChain = NarrowGapMeasure::kChain;
constexpr NarrowGapMeasure kOpening = NarrowGapMeasure::kOpening;

LabeledPolygon poly(const std::vector<Vec2>& v, const std::vector<PointLabel>& l) {
  LabeledPolygon p;
  p.vertices = v;
  p.labels = l;
  return p;
}

// The tests written for the chain rule (the only rule before the opening became the default)
// keep it pinned: `measure` defaults to kChain here, not to HullConfig's default.
Flags filtered(LabeledPolygon p, double gap, NarrowGapMeasure measure = kChain) {
  filterNarrowGaps(p, gap, measure);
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
  filterNarrowGaps(p, 1.2, kChain);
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

// The example: occupied vertices 1.0 m apart with one unknown vertex 0.6 m off the line
// between them. The doorway is 1.0 m wide (< 1.2 m), but the chain through the unknown vertex
// is 2 x sqrt(0.5² + 0.6²) = 1.56 m.
LabeledPolygon bulgingDoorway() {
  return poly({Vec2(0, 0), Vec2(0.5, -0.6), Vec2(1.0, 0), Vec2(1.0, 5), Vec2(0, 5)},
              {L::kOccupied, L::kUnknown, L::kOccupied, L::kOccupied, L::kOccupied});
}

TEST(NarrowGapFilterTest, OpeningBlocksADoorwayWhoseChainBulgesOut) {
  EXPECT_EQ(filtered(bulgingDoorway(), 1.2, kOpening), (Flags{0, 1, 0, 0, 0}));
  EXPECT_EQ(filtered(bulgingDoorway(), 1.2, kChain), (Flags{0, 0, 0, 0, 0}));
  // Each rule switches at its own length: the opening at 1.0 m, the chain at 1.56 m.
  EXPECT_EQ(filtered(bulgingDoorway(), 1.0, kOpening), (Flags{0, 0, 0, 0, 0}));
  EXPECT_EQ(filtered(bulgingDoorway(), 1.0000001, kOpening), (Flags{0, 1, 0, 0, 0}));
  EXPECT_EQ(filtered(bulgingDoorway(), 1.56, kChain), (Flags{0, 0, 0, 0, 0}));
  EXPECT_EQ(filtered(bulgingDoorway(), 1.57, kChain), (Flags{0, 1, 0, 0, 0}));
}

TEST(NarrowGapFilterTest, OpeningIsTheStraightDistanceBetweenTheFlankingObstacles) {
  // A run of three passable vertices making a deep pocket between obstacles 0.9 m apart: the
  // chain is 0.9 + 2 x 2 = 4.9 m, the opening 0.9 m. And a wide doorway (2 m) with the same
  // pocket stays open under both rules.
  const LabeledPolygon pocket = poly(
      {Vec2(0, 0), Vec2(0, -2), Vec2(0.9, -2), Vec2(0.9, 0), Vec2(0.9, 4), Vec2(0, 4)},
      {L::kOccupied, L::kSuccessful, L::kUnknown, L::kOccupied, L::kOccupied, L::kBeyondWindow});
  EXPECT_EQ(filtered(pocket, 1.2, kOpening), (Flags{0, 1, 1, 0, 0, 0}));
  EXPECT_EQ(filtered(pocket, 1.2, kChain), (Flags{0, 0, 0, 0, 0, 0}));
  const LabeledPolygon wide = poly(
      {Vec2(0, 0), Vec2(0, -2), Vec2(2, -2), Vec2(2, 0), Vec2(2, 4), Vec2(0, 4)}, pocket.labels);
  EXPECT_EQ(filtered(wide, 1.2, kOpening), (Flags{0, 0, 0, 0, 0, 0}));
  // A straight doorway (the run on the line between its obstacles) measures the same both ways.
  for (const NarrowGapMeasure m : {kOpening, kChain}) {
    EXPECT_EQ(filtered(doorway(0.8, L::kSuccessful), 1.2, m), (Flags{0, 1, 0, 0, 0}));
    EXPECT_EQ(filtered(doorway(1.2, L::kSuccessful), 1.2, m), (Flags{0, 0, 0, 0, 0}));
  }
}

TEST(NarrowGapFilterTest, OpeningJudgesEveryRunByItsOwnFlanks) {
  // Two runs, each measured between its own obstacle vertices; one wraps past index 0.
  const LabeledPolygon p = poly(
      {Vec2(0, 0), Vec2(0.5, -0.3), Vec2(1, 0), Vec2(3.5, 0), Vec2(2, 1), Vec2(1, 2), Vec2(-1, 1)},
      {L::kSuccessful, L::kUnknown, L::kOccupied, L::kOccupied, L::kSuccessful, L::kOccupied,
       L::kUnknown});
  // Runs: {4} between v3 (3.5, 0) and v5 (1, 2): opening 3.20 m; {6, 0, 1} between v5 and v2
  // (1, 0): opening 2.0 m. Nothing blocked at 1.2 m ...
  EXPECT_EQ(filtered(p, 1.2, kOpening), (Flags{0, 0, 0, 0, 0, 0, 0}));
  // ... the wrapping run goes at 2.1 m, the other at 3.3 m.
  EXPECT_EQ(filtered(p, 2.1, kOpening), (Flags{1, 1, 0, 0, 0, 0, 1}));
  EXPECT_EQ(filtered(p, 3.3, kOpening), (Flags{1, 1, 0, 0, 1, 0, 1}));
}

TEST(NarrowGapFilterTest, ARunAroundOneSmallObstacleIsNotADoorway) {
  // A 4 m open square with one 0.5 m pillar on its boundary (v1, v2): the run v3 ... v0 is
  // flanked by the pillar's two ends, 0.5 m apart, but it goes around the whole hull (chain
  // 15.5 m of a 16 m perimeter). The segment between its flanks is the pillar, not a doorway.
  const LabeledPolygon pillar = poly(
      {Vec2(0, 0), Vec2(1.75, 0), Vec2(2.25, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4)},
      {L::kSuccessful, L::kOccupied, L::kOccupied, L::kSuccessful, L::kUnknown, L::kSuccessful});
  EXPECT_EQ(filtered(pillar, 1.2, kOpening), (Flags{0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(filtered(pillar, 1.2, kChain), (Flags{0, 0, 0, 0, 0, 0}));
  // It is measured by its chain under both rules.
  EXPECT_EQ(filtered(pillar, 15.4, kOpening), (Flags{0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(filtered(pillar, 15.6, kOpening), (Flags{1, 0, 0, 1, 1, 1}));
  // With two more obstacle vertices, (4, 0) and (0, 4), every run is on the short side of the
  // ring again and its opening counts: {0} spans 4.37 m (chain 5.75 m), {4} 5.66 m (chain 8 m).
  LabeledPolygon two = pillar;
  two.labels[3] = L::kOccupied;
  two.labels[5] = L::kOccupied;
  EXPECT_EQ(filtered(two, 4.5, kOpening), (Flags{1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(filtered(two, 4.5, kChain), (Flags{0, 0, 0, 0, 0, 0}));
}

TEST(NarrowGapFilterTest, WithoutTwoObstacleVerticesBothRulesMeasureThePerimeter) {
  // No obstacle vertex: one run measured by the perimeter (4 m), under both rules.
  const LabeledPolygon none = poly({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)},
                                   {L::kSuccessful, L::kUnknown, L::kSuccessful, L::kSuccessful});
  // One obstacle vertex: the run starts and ends at it; the opening would be 0.
  const LabeledPolygon one = poly({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)},
                                  {L::kOccupied, L::kSuccessful, L::kSuccessful, L::kSuccessful});
  for (const NarrowGapMeasure m : {kOpening, kChain}) {
    EXPECT_EQ(filtered(none, 4.0, m), (Flags{0, 0, 0, 0})) << toString(m);
    EXPECT_EQ(filtered(none, 4.5, m), (Flags{1, 1, 1, 1})) << toString(m);
    EXPECT_EQ(filtered(one, 1.2, m), (Flags{0, 0, 0, 0})) << toString(m);
    EXPECT_EQ(filtered(one, 4.5, m), (Flags{0, 1, 1, 1})) << toString(m);
  }
}

TEST(NarrowGapFilterTest, AllObstacleVerticesBlockNothing) {
  const LabeledPolygon p = poly({Vec2(0, 0), Vec2(0.3, 0), Vec2(0.3, 0.3), Vec2(0, 0.3)},
                                {L::kOccupied, L::kBeyondWindow, L::kOccupied, L::kOccupied});
  for (const NarrowGapMeasure m : {kOpening, kChain}) {
    EXPECT_EQ(filtered(p, 1.0e6, m), (Flags{0, 0, 0, 0})) << toString(m);
  }
}

TEST(NarrowGapFilterTest, MeasuresAgreeOnDegeneratePolygons) {
  // A degenerate polygon has at most one obstacle vertex next to a run, so both rules measure
  // the chain (the perimeter).
  for (const NarrowGapMeasure m : {kOpening, kChain}) {
    EXPECT_EQ(filtered(poly({Vec2(1, 1)}, {L::kSuccessful}), 1.2, m), (Flags{1}));
    EXPECT_EQ(filtered(poly({Vec2(0, 0), Vec2(0.5, 0)}, {L::kOccupied, L::kUnknown}), 1.2, m),
              (Flags{0, 1}));
    EXPECT_EQ(filtered(poly({Vec2(0, 0), Vec2(1, 0)}, {L::kSuccessful, L::kUnknown}), 1.2, m),
              (Flags{0, 0}));
  }
}

TEST(NarrowGapFilterTest, BothMeasuresMatchTheNaiveRuleOnRandomPolygons) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> r(0.05, 1.0);
  // Biased towards passable labels so that long runs occur.
  const L table[] = {L::kSuccessful,   L::kOccupied,   L::kUnknown,
                     L::kBeyondWindow, L::kSuccessful, L::kUnknown};
  std::uniform_int_distribution<int> label(0, 5);
  std::uniform_int_distribution<int> size(1, 30);
  std::ptrdiff_t opening_blocked = 0, chain_blocked = 0;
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
    for (const NarrowGapMeasure m : {kOpening, kChain}) {
      const Flags expected = test::naiveNarrowGapFlags(p.vertices, p.labels, gap, m);
      EXPECT_EQ(filtered(p, gap, m), expected) << "trial " << trial << ", " << toString(m);
      if (m == kOpening) opening_blocked += std::count(expected.begin(), expected.end(), 1);
      if (m == kChain) chain_blocked += std::count(expected.begin(), expected.end(), 1);
    }
    // The chain is never shorter than the opening, so it blocks a subset.
    const Flags o = filtered(p, gap, kOpening), c = filtered(p, gap, kChain);
    for (std::size_t i = 0; i < o.size(); ++i) EXPECT_GE(o[i], c[i]) << "trial " << trial;
  }
  // Not vacuous: both rules block vertices, and the opening rule strictly more.
  EXPECT_GT(chain_blocked, 100);
  EXPECT_GT(opening_blocked, chain_blocked);
}

}  // namespace
}  // namespace gg::hull
