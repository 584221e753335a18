#include "geom/clip.h"

#include <gtest/gtest.h>

#include "geom/shapes.h"

namespace swima::geom {
namespace {

TEST(Clip, HalfPlaneKeepsExactAreaOfNonConvexPolygon) {
  // an L shape: 2x2 square less its top-right 1x1 quadrant (area 3)
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_NEAR(Area(l), 3.0, 1e-12);
  EXPECT_NEAR(Area(ClipHalfPlane(l, {0, 1}, 0.5)), 1.0, 1e-12);    // y <= 0.5
  EXPECT_NEAR(Area(ClipHalfPlane(l, {0, 1}, 1.5)), 2.5, 1e-12);    // y <= 1.5
  EXPECT_NEAR(Area(ClipHalfPlane(l, {-1, 0}, -1.5)), 0.5, 1e-12);  // x >= 1.5
  EXPECT_TRUE(ClipHalfPlane(l, {0, 1}, -1.0).empty());             // y <= -1: nothing
}

TEST(Clip, ConvexClipIsTheIntersection) {
  const Polygon a = MakeRectangle({0, 0}, 2, 2);
  const Polygon b = MakeRectangle({1, 1}, 2, 2);
  EXPECT_NEAR(Area(ClipConvex(a, b)), 1.0, 1e-12);
  const Polygon far = MakeRectangle({5, 5}, 1, 1);
  EXPECT_TRUE(ClipConvex(a, far).empty());
  // an L shape clipped by a square over its missing quadrant keeps only the overlap
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_NEAR(Area(ClipConvex(l, MakeRectangle({1.5, 1.5}, 1, 1))), 0.0, 1e-12);
  EXPECT_NEAR(Area(ClipConvex(l, MakeRectangle({1, 1}, 1, 1))), 0.75, 1e-12);
}

}  // namespace
}  // namespace swima::geom
