#include "geom/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geom/ccw_polygon.h"
#include "geom/shapes.h"

namespace swima::geom {
namespace {

const Polygon kUnitSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
// a "U" opening upwards: concave, notch between x = 1 and x = 2 above y = 1.
const Polygon kU{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};

TEST(Polygon, AreaAndOrientation) {
  EXPECT_DOUBLE_EQ(SignedArea(kUnitSquare), 1.0);
  Polygon cw(kUnitSquare.rbegin(), kUnitSquare.rend());
  EXPECT_DOUBLE_EQ(SignedArea(cw), -1.0);
  EXPECT_DOUBLE_EQ(Area(cw), 1.0);
  EXPECT_FALSE(IsCounterClockwise(cw));
  EXPECT_TRUE(IsCounterClockwise(MakeCounterClockwise(cw)));
  EXPECT_DOUBLE_EQ(Area(kU), 7.0);
  EXPECT_DOUBLE_EQ(SignedArea(Polygon{{0, 0}, {1, 1}}), 0.0);
  EXPECT_DOUBLE_EQ(Perimeter(kUnitSquare), 4.0);
}

TEST(Polygon, CentroidAndBox) {
  const Vec2 c = Centroid(MakeRectangle({5, -2}, 2, 4, 0.3));
  EXPECT_NEAR(c.x, 5.0, 1e-12);
  EXPECT_NEAR(c.y, -2.0, 1e-12);
  const Box b = BoundingBox(kU);
  EXPECT_EQ(b.min.x, 0.0);
  EXPECT_EQ(b.max.y, 3.0);
}

TEST(Polygon, PointInPolygonHandlesConcavity) {
  EXPECT_TRUE(PointInPolygon({0.5, 0.5}, kUnitSquare));
  EXPECT_FALSE(PointInPolygon({1.5, 0.5}, kUnitSquare));
  EXPECT_TRUE(PointInPolygon({0.5, 2.5}, kU));
  EXPECT_FALSE(PointInPolygon({1.5, 2.0}, kU));  // in the notch
  EXPECT_TRUE(PointInPolygon({1.5, 0.5}, kU));
  EXPECT_TRUE(PointInOrOnPolygon({1.0, 0.5}, kUnitSquare));  // on an edge
  EXPECT_FALSE(PointInPolygon({0.5, 0.5}, Polygon{{0, 0}, {1, 1}}));
}

TEST(Polygon, Distances) {
  EXPECT_DOUBLE_EQ(DistanceToBoundary({0.5, 0.25}, kUnitSquare), 0.25);
  EXPECT_DOUBLE_EQ(DistanceToBoundary({2, 0.5}, kUnitSquare), 1.0);
}

TEST(Polygon, SelfIntersection) {
  EXPECT_TRUE(IsSimple(kUnitSquare));
  EXPECT_TRUE(IsSimple(kU));
  const Polygon bowtie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const auto hit = FindSelfIntersection(bowtie);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->first, 0u);
  EXPECT_EQ(hit->second, 2u);
  // a vertex touching a non-adjacent edge
  EXPECT_FALSE(IsSimple(Polygon{{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}));
  // an edge folding back on its neighbour (a spike)
  EXPECT_FALSE(IsSimple(Polygon{{0, 0}, {2, 0}, {1, 0}, {1, 1}}));
  EXPECT_FALSE(IsSimple(Polygon{{0, 0}, {1, 0}}));
}

TEST(Polygon, PolygonWithinAndOverlap) {
  const Polygon inner = MakeRectangle({0.5, 0.5}, 0.5, 0.5);
  EXPECT_TRUE(PolygonWithin(inner, kUnitSquare));
  EXPECT_TRUE(PolygonWithin(kUnitSquare, kUnitSquare));  // touching counts as within
  EXPECT_FALSE(PolygonWithin(MakeRectangle({1.0, 0.5}, 0.5, 0.5), kUnitSquare));
  // all vertices inside the U, but the edge crosses the notch
  EXPECT_FALSE(PolygonWithin(Polygon{{0.5, 2}, {2.5, 2}, {2.5, 2.5}, {0.5, 2.5}}, kU));
  EXPECT_TRUE(PolygonsOverlap(inner, kUnitSquare));
  EXPECT_FALSE(PolygonsOverlap(MakeRectangle({5, 5}, 1, 1), kUnitSquare));
}

TEST(Polygon, CcwPolygonOrientsWhatItIsGiven) {
  const Polygon cw{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  const CcwPolygon ccw(cw);
  EXPECT_TRUE(IsCounterClockwise(ccw));
  EXPECT_NEAR(SignedArea(ccw), 1.0, 1e-12);
  EXPECT_EQ(ccw.size(), 4u);
  EXPECT_TRUE(IsCounterClockwise(CcwPolygon{{0, 0}, {0, 2}, {2, 2}, {2, 0}}));
  // the inset of a polygon written clockwise shrinks it (a clockwise inset would grow it).
  const auto inset = InsetPolygon(ccw, 0.25);
  ASSERT_TRUE(inset.has_value());
  EXPECT_NEAR(Area(*inset), 0.25, 1e-12);
}

TEST(Polygon, InsetRectangle) {
  const CcwPolygon rect(MakeRectangle({0, 0}, 4, 2));
  const auto inset = InsetPolygon(rect, 0.5);
  ASSERT_TRUE(inset.has_value());
  EXPECT_NEAR(Area(*inset), 3.0 * 1.0, 1e-12);
  for (const Vec2& p : *inset) {
    EXPECT_NEAR(std::abs(p.x), 1.5, 1e-12);
    EXPECT_NEAR(std::abs(p.y), 0.5, 1e-12);
  }
  EXPECT_FALSE(InsetPolygon(rect, 1.0).has_value());  // collapses
  EXPECT_FALSE(InsetPolygon(rect, -0.1).has_value());
}

TEST(Polygon, InsetRoundedRectangleBeyondItsCornerRadius) {
  // an inset larger than the corner radius collapses the arcs into mitred corners.
  const CcwPolygon pond(MakeRoundedRectangle({0, 0}, 4, 2, 0.2, 8));
  const auto inset = InsetPolygon(pond, 0.5);
  ASSERT_TRUE(inset.has_value());
  EXPECT_TRUE(IsSimple(*inset));
  EXPECT_TRUE(PolygonWithin(*inset, pond));
  EXPECT_NEAR(Area(*inset), 3.0, 1e-9);
  for (const Vec2& p : *inset) EXPECT_GE(DistanceToBoundary(p, pond), 0.5 - 1e-9);
}

TEST(Polygon, InsetConcavePolygon) {
  const auto inset = InsetPolygon(CcwPolygon(kU), 0.2);
  ASSERT_TRUE(inset.has_value());
  EXPECT_TRUE(IsSimple(*inset));
  EXPECT_TRUE(PolygonWithin(*inset, kU));
  EXPECT_FALSE(PointInPolygon({1.5, 2.0}, *inset));
  EXPECT_FALSE(InsetPolygon(CcwPolygon(kU), 0.6).has_value());  // the arms are 1 m wide
}

}  // namespace
}  // namespace swima::geom
