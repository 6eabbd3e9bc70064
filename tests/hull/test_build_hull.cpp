#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "support/hull_checks.h"
#include "support/rrt_point_sets.h"
#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/hull/hull_builder.h"

namespace gg::hull {
namespace {

using L = PointLabel;

void addNode(ExplorationTree& t, double x, double y) {
  t.nodes.push_back({Vec3(x, y, 0.75), t.nodes.empty() ? -1 : 0, 0.0});
}
void addFailure(ExplorationTree& t, double x, double y, PointLabel l) {
  t.failures.push_back({Vec3(x, y, 0.75), l, 0, 0.5});
}

// A 6 m x 6 m room: nodes on a 1 m grid inside, occupied wall failures every 0.5 m, and in the
// top wall a doorway between occupied points at x = 2 and x = door_end whose points are unknown
// (the tree saw the frontier through it).
ExplorationTree room(double door_end) {
  ExplorationTree t;
  for (int i = 1; i <= 5; ++i) {
    for (int j = 1; j <= 5; ++j) addNode(t, i, j);
  }
  for (int k = 0; k < 12; ++k) {
    const double s = 0.5 * k;
    addFailure(t, s, 0.0, L::kOccupied);
    addFailure(t, 6.0, s, L::kOccupied);
    addFailure(t, 6.0 - s, 6.0, (6.0 - s > 2.0 && 6.0 - s < door_end) ? L::kUnknown : L::kOccupied);
    addFailure(t, 0.0, 6.0 - s, L::kOccupied);
  }
  return t;
}

TEST(BuildHullTest, DoorwayNarrowerThanTwoRobotSizesIsBlocked) {
  const LabeledPolygon narrow = buildHull(room(3.0), HullConfig());
  ASSERT_EQ(narrow.size(), 48u);  // the wall points, a convex square with 0.5 m edges
  int unknown = 0;
  for (std::size_t i = 0; i < narrow.size(); ++i) {
    if (narrow.labels[i] != L::kUnknown) continue;
    ++unknown;
    EXPECT_EQ(narrow.blocked[i], 1);
    EXPECT_FALSE(narrow.passable(i));
  }
  EXPECT_EQ(unknown, 1);

  const LabeledPolygon wide = buildHull(room(4.0), HullConfig());
  unknown = 0;
  for (std::size_t i = 0; i < wide.size(); ++i) {
    if (wide.labels[i] != L::kUnknown) continue;
    ++unknown;
    EXPECT_TRUE(wide.passable(i));
  }
  EXPECT_EQ(unknown, 3);
}

// A deck 2.8 m above the room (issue #23) whose wall stands over the doorway: its occupied
// points share the doorway's x/y, and would close it in a single 2-D hull of every point.
TEST(BuildHullTest, ADeckAboveNeverClosesTheRoomsDoorway) {
  ExplorationTree t = room(4.0);
  for (double x = 2.0; x <= 4.0 + 1e-9; x += 0.25) {
    t.failures.push_back({Vec3(x, 6.0, 0.75 + 2.8), L::kOccupied, 0, 0.5});
  }
  const auto passableUnknown = [](const LabeledPolygon& h) {
    int n = 0;
    for (std::size_t i = 0; i < h.size(); ++i) n += h.labels[i] == L::kUnknown && h.passable(i);
    return n;
  };
  HullConfig split;
  ASSERT_GT(split.storey_band_m, 0.0);  // the default splits by storey
  EXPECT_EQ(passableUnknown(buildHull(t, split)), 3);
  EXPECT_EQ(passableUnknown(buildHull(room(4.0), split)), 3);
  HullConfig single;
  single.storey_band_m = 0.0;  // the official code's one hull
  EXPECT_EQ(passableUnknown(buildHull(t, single)), 0);
  // A deck below is another storey too.
  ExplorationTree below = room(4.0);
  for (double x = 2.0; x <= 4.0 + 1e-9; x += 0.25) {
    below.failures.push_back({Vec3(x, 6.0, 0.75 - 2.8), L::kOccupied, 0, 0.5});
  }
  EXPECT_EQ(passableUnknown(buildHull(below, split)), 3);
}

// The room with a 1.0 m doorway in its top wall between occupied points at x = 2.5 and 3.5,
// through which the tree saw one unknown point 0.7 m beyond the wall line.
ExplorationTree bulgingDoorRoom() {
  ExplorationTree t = room(0.0);
  t.failures.erase(std::remove_if(t.failures.begin(), t.failures.end(),
                                  [](const ExpansionFailure& f) {
                                    return f.position.x() == 3.0 && f.position.y() == 6.0;
                                  }),
                   t.failures.end());
  addFailure(t, 3.0, 6.7, L::kUnknown);
  return t;
}

TEST(BuildHullTest, NarrowGapMeasureIsSelectable) {
  const ExplorationTree t = bulgingDoorRoom();
  HullConfig chain;
  chain.narrow_gap_measure = NarrowGapMeasure::kChain;
  for (const HullConfig& c : {HullConfig(), chain}) {
    const LabeledPolygon p = buildHull(t, c);
    EXPECT_EQ(test::hullProblem(collectHullPoints(t), c, p), "");
    const auto it = std::find(p.vertices.begin(), p.vertices.end(), Vec2(3.0, 6.7));
    ASSERT_NE(it, p.vertices.end());
    const auto i = static_cast<std::size_t>(it - p.vertices.begin());
    // Flanked by the doorway's occupied posts: opening 1.0 m, chain 2 x 0.86 m.
    EXPECT_EQ(p.vertices[(i + 1) % p.size()], Vec2(2.5, 6.0));
    EXPECT_EQ(p.vertices[(i + p.size() - 1) % p.size()], Vec2(3.5, 6.0));
    EXPECT_EQ(p.labels[i], L::kUnknown);
    // The default (opening) closes the 1.0 m doorway; the chain rule keeps it open.
    EXPECT_EQ(p.passable(i), c.narrow_gap_measure == NarrowGapMeasure::kChain)
        << toString(c.narrow_gap_measure);
  }
}

TEST(BuildHullTest, FullyWrappedTreeHasNoPassableVertex) {
  const LabeledPolygon p = buildHull(room(0.0), HullConfig());
  ASSERT_GE(p.size(), 3u);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_FALSE(p.passable(i));
}

TEST(BuildHullTest, HullIsCcwFromTheSmallestVertexAndContainsEverySite) {
  const ExplorationTree t = room(4.0);
  const LabeledPolygon p = buildHull(t, HullConfig());
  EXPECT_EQ(p.vertices.front(), Vec2(0, 0));
  EXPECT_EQ(p.vertices[1], Vec2(0.5, 0));
  EXPECT_EQ(test::hullProblem(collectHullPoints(t), HullConfig(), p), "");
}

TEST(BuildHullTest, DegenerateInputsGiveFewerThanThreeVertices) {
  const HullConfig c;
  ExplorationTree t;
  EXPECT_EQ(buildHull(t, c).size(), 0u);

  addNode(t, 1.0, 2.0);
  LabeledPolygon p = buildHull(t, c);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.vertices[0], Vec2(1.0, 2.0));
  EXPECT_EQ(p.labels[0], L::kSuccessful);
  EXPECT_EQ(p.blocked[0], 1);  // a lone passable vertex: perimeter 0 < 1.2 m

  addFailure(t, 0.0, 0.0, L::kOccupied);
  p = buildHull(t, c);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.vertices[0], Vec2(0.0, 0.0));
  EXPECT_EQ(p.labels[0], L::kOccupied);
  EXPECT_EQ(p.vertices[1], Vec2(1.0, 2.0));

  // Collinear: the two extreme sites.
  ExplorationTree line;
  for (int i = 0; i < 10; ++i) addNode(line, 3.0 - i, 1.0 + 2.0 * i);
  p = buildHull(line, c);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.vertices[0], Vec2(-6.0, 19.0));
  EXPECT_EQ(p.vertices[1], Vec2(3.0, 1.0));
}

TEST(BuildHullTest, DuplicatesMergeWithLabelPrecedence) {
  ExplorationTree t;
  for (int i = 0; i < 5; ++i) addNode(t, 1.0, 1.0);
  addFailure(t, 1.0, 1.0, L::kUnknown);
  addFailure(t, 1.0, 1.0, L::kOccupied);
  const LabeledPolygon p = buildHull(t, HullConfig());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.labels[0], L::kOccupied);
  EXPECT_EQ(p.blocked[0], 0);
}

TEST(BuildHullTest, PointsThatSnapToOneMillimetreBecomeOneVertex) {
  ExplorationTree t;
  // On both sides of a 0.5 m cell border, but within the same millimetre.
  addNode(t, 1.0, 1.0);
  addFailure(t, 0.99996, 1.0002, L::kUnknown);
  addFailure(t, 1.0004, 0.9996, L::kSuccessful);
  const LabeledPolygon p = buildHull(t, HullConfig());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.vertices[0], Vec2(1.0, 1.0));
  EXPECT_EQ(p.labels[0], L::kUnknown);
}

TEST(BuildHullTest, UnusablePointsAreIgnored) {
  ExplorationTree t = room(4.0);
  const LabeledPolygon ref = buildHull(t, HullConfig());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  addFailure(t, nan, 1.0, L::kOccupied);
  addFailure(t, 1.0, std::numeric_limits<double>::infinity(), L::kOccupied);
  addFailure(t, 5e6, 1.0, L::kOccupied);
  const LabeledPolygon p = buildHull(t, HullConfig());
  EXPECT_EQ(p.vertices, ref.vertices);
  EXPECT_EQ(p.labels, ref.labels);
}

TEST(BuildHullTest, InvalidConfigThrows) {
  HullConfig c;
  c.max_edge_length = 0.0;
  EXPECT_THROW(buildHull(room(4.0), c), ConfigError);
}

TEST(BuildHullTest, PrecedenceDecidesTheVertexLabels) {
  ExplorationTree t;
  addNode(t, 0.1, 0.1);
  addFailure(t, 0.2, 0.2, L::kOccupied);
  addNode(t, 5.0, 0.5);
  addNode(t, 0.5, 5.0);
  HullConfig c;
  EXPECT_EQ(buildHull(t, c).labels[0], L::kOccupied);
  c.label_precedence = {L::kSuccessful, L::kUnknown, L::kOccupied, L::kBeyondWindow};
  const LabeledPolygon p = buildHull(t, c);
  EXPECT_EQ(p.labels[0], L::kSuccessful);
  EXPECT_EQ(p.vertices[0], Vec2(0.1, 0.1));
}

TEST(BuildHullTest, DeterministicAndIndependentOfInputOrder) {
  std::mt19937 rng(42);
  const test::RoomWorld w = test::makeRoomWorld(rng, 2, 2);
  ExplorationTree t = test::growRrt(w, 800, rng);
  const HullConfig c;
  const LabeledPolygon ref = buildHull(t, c);
  ASSERT_GE(ref.size(), 3u);
  const LabeledPolygon again = buildHull(t, c);
  EXPECT_EQ(again.vertices, ref.vertices);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(t.nodes.begin(), t.nodes.end(), rng);
    std::shuffle(t.failures.begin(), t.failures.end(), rng);
    const LabeledPolygon p = buildHull(t, c);
    EXPECT_EQ(p.vertices, ref.vertices);
    EXPECT_EQ(p.labels, ref.labels);
    EXPECT_EQ(p.blocked, ref.blocked);
  }
}

}  // namespace
}  // namespace gg::hull
