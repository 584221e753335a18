#include "geom/convex.h"

#include <gtest/gtest.h>

#include <numbers>

#include "geom/shapes.h"

namespace swima::geom {
namespace {

TEST(Convex, IsConvexTellsAnLShapeFromARectangle) {
  EXPECT_TRUE(IsConvex(MakeRectangle({0, 0}, 2, 1)));
  const Polygon cw = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_TRUE(IsConvex(cw));
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_FALSE(IsConvex(l));
  EXPECT_FALSE(IsConvex({{0, 0}, {1, 0}}));
}

TEST(Convex, HullOfAnLShapeDropsTheReflexCornerAndIsCounterClockwise) {
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const Polygon hull = ConvexHull(l);
  const Polygon expected = {{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(hull, expected);
  EXPECT_NEAR(SignedArea(hull), 3.5, 1e-12);
  // collinear points on an edge are dropped
  EXPECT_EQ(ConvexHull({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}).size(), 4u);
}

TEST(Convex, MinWidthSweepFollowsLongAxis) {
  EXPECT_NEAR(MinWidthSweepAngle(MakeRectangle({0, 0}, 4.0, 3.0)), 0.0, 1e-9);
  EXPECT_NEAR(MinWidthSweepAngle(MakeRectangle({0, 0}, 2.0, 5.0)), std::numbers::pi / 2, 1e-9);
  // a long thin parallelogram tilted by 30 degrees
  const Vec2 u = UnitFromAngle(std::numbers::pi / 6);
  const Vec2 v = UnitFromAngle(std::numbers::pi / 6 + std::numbers::pi / 2);
  const Polygon p = {{0, 0}, 5.0 * u, 5.0 * u + v, v};
  EXPECT_NEAR(MinWidthSweepAngle(p), std::numbers::pi / 6, 1e-9);
  EXPECT_EQ(MinWidthSweepAngle({{0, 0}, {1, 1}}), 0.0);
}

}  // namespace
}  // namespace swima::geom
