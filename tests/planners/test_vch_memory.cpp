// The exploration-wide V_ch memory on hand-made cases: what it stores, what it hands to the
// next window, and that the pruning rule then treats its points as any carried V_ch.
#include <vector>

#include <gtest/gtest.h>

#include "gg/planners/support/vch_memory.h"
#include "gg/planners/support/vch_pruning.h"

namespace gg::planners {
namespace {

VchPoint pt(double x, double y, PointLabel l, double z = 0.75) { return {Vec3(x, y, z), l}; }

TEST(VchMemoryTest, KeepsSuccessfulAndOccupiedPointsOnePerCell) {
  VchMemory m(0.5);
  m.record({pt(0.1, 0.1, PointLabel::kSuccessful), pt(0.2, 0.3, PointLabel::kSuccessful),
            pt(3.1, 0.1, PointLabel::kUnknown), pt(4.1, 0.1, PointLabel::kBeyondWindow),
            pt(1.1, 0.1, PointLabel::kOccupied)});
  // (0.1, 0.1) and (0.2, 0.3) share the cell [0, 0.5)^2; unknown and beyond-window are dropped.
  EXPECT_EQ(m.size(), 2u);
  std::vector<VchPoint> out;
  VchWindow w;
  w.centre = Vec2(0.0, 0.0);
  m.appendNear(w, &out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].position, Vec3(0.1, 0.1, 0.75));  // the first point of a cell stays
  EXPECT_EQ(out[1].label, PointLabel::kOccupied);
  // Another storey is another cell.
  m.record({pt(0.1, 0.1, PointLabel::kSuccessful, 3.75)});
  EXPECT_EQ(m.size(), 3u);
}

TEST(VchMemoryTest, AnOccupiedPointIsPersistent) {
  VchMemory m(0.5);
  m.record({pt(1.1, 1.1, PointLabel::kSuccessful)});
  m.record({pt(1.2, 1.2, PointLabel::kOccupied)});
  m.record({pt(1.3, 1.3, PointLabel::kSuccessful)});
  std::vector<VchPoint> out;
  m.appendNear(VchWindow{}, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].label, PointLabel::kOccupied);
  EXPECT_EQ(out[0].position, Vec3(1.2, 1.2, 0.75));
}

TEST(VchMemoryTest, HandsOnlyThePrunedRangeAndThePruningRuleRelabelsTheMargin) {
  VchMemory m(0.5);
  // A row of successful points from x = 0 to 40 along y = 0, and an occupied one at (16, 0.3).
  std::vector<VchPoint> row;
  for (int i = 0; i <= 40; ++i) row.push_back(pt(i + 0.25, 0.25, PointLabel::kSuccessful));
  row.push_back(pt(16.25, 0.75, PointLabel::kOccupied));
  m.record(row);
  VchWindow w;  // x in [-15, 15] around 0, 2 m margin: the pruned range is |x| <= 17
  w.centre = Vec2(0.0, 0.0);
  std::vector<VchPoint> near;
  m.appendNear(w, &near);
  // x = 0.25 ... 16.25: 17 successful points and the occupied one.
  ASSERT_EQ(near.size(), 18u);
  const std::vector<VchPoint> pruned = pruneCarriedVch(near, w);
  int beyond = 0, successful = 0;
  for (const VchPoint& p : pruned) {
    if (p.label == PointLabel::kBeyondWindow) ++beyond;
    if (p.label == PointLabel::kSuccessful) ++successful;
    EXPECT_LE(p.position.x(), 17.0);
  }
  // Inside |x| <= 15: 15 successful points (0.25 ... 14.25); 15.25, 16.25 and the occupied
  // point at 16.25 lie in the margin and become beyond-window.
  EXPECT_EQ(successful, 15);
  EXPECT_EQ(beyond, 3);
}

TEST(VchMemoryTest, RejectsABadCell) {
  EXPECT_THROW(VchMemory(0.0), std::invalid_argument);
  EXPECT_THROW(VchMemory(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace gg::planners
