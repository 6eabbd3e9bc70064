#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "gg/gain/point_in_polygon.h"

namespace gg::gain {
namespace {

hull::LabeledPolygon polygon(const std::vector<Vec2>& v) {
  hull::LabeledPolygon p;
  p.vertices = v;
  p.labels.assign(v.size(), PointLabel::kSuccessful);
  p.blocked.assign(v.size(), 0);
  return p;
}

// A 2 x 2 square with a notch cut into its top edge: (0,0) (2,0) (2,2) (1.5,2) (1,1) (0.5,2) (0,2).
hull::LabeledPolygon notchedSquare() {
  return polygon({{0, 0}, {2, 0}, {2, 2}, {1.5, 2}, {1, 1}, {0.5, 2}, {0, 2}});
}

TEST(PointInPolygonTest, InsideAndOutsideOfANotchedSquare) {
  const auto p = notchedSquare();
  EXPECT_EQ(pointInPolygon(p, Vec2(0.5, 0.5)), PolygonSide::kInside);
  EXPECT_EQ(pointInPolygon(p, Vec2(1.0, 1.5)), PolygonSide::kOutside);  // in the notch
  EXPECT_EQ(pointInPolygon(p, Vec2(1.0, 0.99)), PolygonSide::kInside);  // just below its tip
  EXPECT_EQ(pointInPolygon(p, Vec2(3.0, 1.0)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(p, Vec2(-0.001, 1.0)), PolygonSide::kOutside);
}

TEST(PointInPolygonTest, PointsExactlyOnEdgesAndVerticesAreOnBoundary) {
  const auto p = notchedSquare();
  for (const Vec2& q : {Vec2(1, 0), Vec2(2, 1), Vec2(0, 1.234), Vec2(0.25, 2), Vec2(1.75, 2),
                        Vec2(0, 0), Vec2(2, 2), Vec2(1, 1), Vec2(0.75, 1.5), Vec2(1.25, 1.5)}) {
    EXPECT_EQ(pointInPolygon(p, q), PolygonSide::kOnBoundary) << q.transpose();
  }
  // The lattice is the millimetre: 0.4 mm off an edge rounds onto it, 0.6 mm does not.
  EXPECT_EQ(pointInPolygon(p, Vec2(2.0004, 1.0)), PolygonSide::kOnBoundary);
  EXPECT_EQ(pointInPolygon(p, Vec2(2.0006, 1.0)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(p, Vec2(1.9994, 1.0)), PolygonSide::kInside);
}

TEST(PointInPolygonTest, HorizontalRayThroughVerticesCountsOnce) {
  // A diamond: the horizontal line through the side vertices passes exactly through them.
  const auto p = polygon({{0, -1}, {1, 0}, {0, 1}, {-1, 0}});
  EXPECT_EQ(pointInPolygon(p, Vec2(-0.5, 0.0)), PolygonSide::kInside);
  EXPECT_EQ(pointInPolygon(p, Vec2(0.0, 0.0)), PolygonSide::kInside);
  EXPECT_EQ(pointInPolygon(p, Vec2(-2.0, 0.0)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(p, Vec2(2.0, 0.0)), PolygonSide::kOutside);
  // A horizontal edge level with the point: the edge itself is boundary, beside it outside.
  const auto r = polygon({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  EXPECT_EQ(pointInPolygon(r, Vec2(-1.0, 1.0)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(r, Vec2(3.0, 0.0)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(r, Vec2(1.0, 1.0)), PolygonSide::kOnBoundary);
}

TEST(PointInPolygonTest, OrientationAndStartingVertexDoNotMatter) {
  const auto p = notchedSquare();
  for (std::size_t shift = 0; shift < p.size(); ++shift) {
    std::vector<Vec2> v;
    for (std::size_t i = 0; i < p.size(); ++i) v.push_back(p.vertices[(i + shift) % p.size()]);
    const auto rotated = polygon(v);
    std::vector<Vec2> rv(v.rbegin(), v.rend());
    const auto reversed = polygon(rv);
    for (const Vec2& q : {Vec2(0.5, 0.5), Vec2(1, 1.5), Vec2(1, 1), Vec2(2, 2), Vec2(5, 5)}) {
      EXPECT_EQ(pointInPolygon(rotated, q), pointInPolygon(p, q));
      EXPECT_EQ(pointInPolygon(reversed, q), pointInPolygon(p, q));
    }
  }
}

TEST(PointInPolygonTest, DegeneratePolygonsHaveNoInsideAndNoBoundary) {
  EXPECT_EQ(pointInPolygon(polygon({}), Vec2(0, 0)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(polygon({{0, 0}}), Vec2(0, 0)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(polygon({{0, 0}, {1, 0}}), Vec2(0.5, 0)), PolygonSide::kOutside);
  // Three collinear vertices: a zero-area ring whose edges do exist.
  EXPECT_EQ(pointInPolygon(polygon({{0, 0}, {1, 0}, {2, 0}}), Vec2(0.5, 0)),
            PolygonSide::kOnBoundary);
  EXPECT_EQ(pointInPolygon(polygon({{0, 0}, {1, 0}, {2, 0}}), Vec2(0.5, 0.1)),
            PolygonSide::kOutside);
}

TEST(PointInPolygonTest, SelfIntersectingRingUsesTheEvenOddRule) {
  // A bow tie: both lobes are inside, the crossing point is on the boundary.
  const auto p = polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}});
  EXPECT_EQ(pointInPolygon(p, Vec2(0.3, 1.0)), PolygonSide::kInside);
  EXPECT_EQ(pointInPolygon(p, Vec2(1.7, 1.0)), PolygonSide::kInside);
  EXPECT_EQ(pointInPolygon(p, Vec2(1.0, 0.3)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(p, Vec2(1.0, 1.0)), PolygonSide::kOnBoundary);
}

TEST(PointInPolygonTest, NonFiniteQueriesAreOutsideAndBadVerticesThrow) {
  const auto p = notchedSquare();
  EXPECT_EQ(pointInPolygon(p, Vec2(NAN, 0.5)), PolygonSide::kOutside);
  EXPECT_EQ(pointInPolygon(p, Vec2(2e6, 0.5)), PolygonSide::kOutside);
  EXPECT_THROW(pointInPolygon(polygon({{0, 0}, {1, NAN}, {0, 1}}), Vec2(0, 0)),
               std::invalid_argument);
  EXPECT_STREQ(toString(PolygonSide::kOnBoundary), "on_boundary");
}

}  // namespace
}  // namespace gg::gain
