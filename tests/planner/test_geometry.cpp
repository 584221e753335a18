#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "swima/planner/geometry.h"

namespace swima::planner {
namespace {

TEST(Geometry, AreaAndOrientation) {
  const Polygon r = MakeRectangle(Vec2(1.0, 2.0), 3.0, 2.0);
  EXPECT_NEAR(SignedArea(r), 6.0, 1e-12);
  Polygon cw(r.rbegin(), r.rend());
  EXPECT_NEAR(SignedArea(cw), -6.0, 1e-12);
  EXPECT_NEAR(SignedArea(MakeCounterClockwise(cw)), 6.0, 1e-12);
  // rounded rectangle: w*h - (4 - pi) r^2, approximately (polygonal arcs)
  const Polygon rr = MakeRoundedRectangle(Vec2(0, 0), 4.0, 3.0, 0.4, 32);
  EXPECT_NEAR(Area(rr), 12.0 - (4.0 - std::numbers::pi) * 0.16, 1e-3);
}

TEST(Geometry, ClipHalfPlaneKeepsExactAreaOfNonConvexPolygon) {
  // an L shape: 2x2 square less its top-right 1x1 quadrant (area 3)
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_NEAR(Area(l), 3.0, 1e-12);
  EXPECT_NEAR(Area(ClipHalfPlane(l, Vec2(0, 1), 0.5)), 1.0, 1e-12);    // y <= 0.5
  EXPECT_NEAR(Area(ClipHalfPlane(l, Vec2(0, 1), 1.5)), 2.5, 1e-12);    // y <= 1.5
  EXPECT_NEAR(Area(ClipHalfPlane(l, Vec2(-1, 0), -1.5)), 0.5, 1e-12);  // x >= 1.5
}

TEST(Geometry, LineIntervalsThroughNonConvexPolygon) {
  // U shape: the line y = 1.5 crosses both arms
  const Polygon u = {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const auto iv = LinePolygonIntervals(u, Vec2(-1, 1.5), Vec2(1, 0));
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_NEAR(iv[0].lo, 1.0, 1e-12);
  EXPECT_NEAR(iv[0].hi, 2.0, 1e-12);
  EXPECT_NEAR(iv[1].lo, 3.0, 1e-12);
  EXPECT_NEAR(iv[1].hi, 4.0, 1e-12);
}

TEST(Geometry, CapsuleIntervalMatchesDistance) {
  const Vec2 a(1.0, 1.0);
  const Vec2 b(2.0, 1.5);
  const Vec2 o(0.0, 1.2);
  const Vec2 d(1.0, 0.0);
  const auto iv = LineCapsuleInterval(o, d, a, b, 0.1);
  ASSERT_TRUE(iv.has_value());
  for (double t = -1.0; t < 4.0; t += 0.001) {
    const bool in = SegmentDistance(o + t * d, a, b) <= 0.1;
    const bool in_iv = t >= iv->lo && t <= iv->hi;
    if (std::abs(SegmentDistance(o + t * d, a, b) - 0.1) > 1e-6) {
      ASSERT_EQ(in, in_iv) << "t=" << t;
    }
  }
}

TEST(Geometry, IntervalAlgebra) {
  const auto diff = SubtractIntervals({{0, 10}}, {{2, 3}, {2.5, 4}, {8, 12}});
  ASSERT_EQ(diff.size(), 2u);
  EXPECT_DOUBLE_EQ(diff[0].lo, 0);
  EXPECT_DOUBLE_EQ(diff[0].hi, 2);
  EXPECT_DOUBLE_EQ(diff[1].lo, 4);
  EXPECT_DOUBLE_EQ(diff[1].hi, 8);
  const auto both = IntersectIntervals({{0, 5}, {6, 9}}, {{4, 7}});
  ASSERT_EQ(both.size(), 2u);
  EXPECT_DOUBLE_EQ(both[0].lo, 4);
  EXPECT_DOUBLE_EQ(both[1].hi, 7);
}

TEST(Geometry, MinWidthSweepFollowsLongAxis) {
  EXPECT_NEAR(MinWidthSweepAngle(MakeRectangle(Vec2(0, 0), 4.0, 3.0)), 0.0, 1e-9);
  EXPECT_NEAR(MinWidthSweepAngle(MakeRectangle(Vec2(0, 0), 2.0, 5.0)), std::numbers::pi / 2, 1e-9);
  // a long thin parallelogram tilted by 30 degrees
  const Vec2 u = UnitFromAngle(std::numbers::pi / 6);
  const Vec2 v = UnitFromAngle(std::numbers::pi / 6 + std::numbers::pi / 2);
  const Polygon p = {Vec2(0, 0), 5.0 * u, 5.0 * u + v, v};
  EXPECT_NEAR(MinWidthSweepAngle(p), std::numbers::pi / 6, 1e-9);
}

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(WrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5 - 4 * std::numbers::pi), 0.5, 1e-12);
}

}  // namespace
}  // namespace swima::planner
