#include "geom/line_intervals.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geom/segment.h"

namespace swima::geom {
namespace {

TEST(LineIntervals, ThroughNonConvexPolygon) {
  // U shape: the line y = 1.5 crosses both arms
  const Polygon u = {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const auto iv = LinePolygonIntervals(u, {-1, 1.5}, {1, 0});
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_NEAR(iv[0].lo, 1.0, 1e-12);
  EXPECT_NEAR(iv[0].hi, 2.0, 1e-12);
  EXPECT_NEAR(iv[1].lo, 3.0, 1e-12);
  EXPECT_NEAR(iv[1].hi, 4.0, 1e-12);
  EXPECT_TRUE(LinePolygonIntervals(u, {-1, 3.0}, {1, 0}).empty());  // above the U
}

TEST(LineIntervals, CapsuleIntervalMatchesDistance) {
  const Vec2 a{1.0, 1.0};
  const Vec2 b{2.0, 1.5};
  const Vec2 o{0.0, 1.2};
  const Vec2 d{1.0, 0.0};
  const auto iv = LineCapsuleInterval(o, d, a, b, 0.1);
  ASSERT_TRUE(iv.has_value());
  int inside = 0;
  for (double t = -1.0; t < 4.0; t += 0.001) {
    const double dist = DistanceToSegment(o + t * d, a, b);
    const bool in_iv = t >= iv->lo && t <= iv->hi;
    if (std::abs(dist - 0.1) > 1e-6) {
      ASSERT_EQ(dist <= 0.1, in_iv) << "t=" << t;
    }
    inside += in_iv ? 1 : 0;
  }
  EXPECT_GT(inside, 0);
  EXPECT_FALSE(LineCapsuleInterval({0, 5}, d, a, b, 0.1).has_value());  // far above
}

}  // namespace
}  // namespace swima::geom
