#include "swima/render/triangulate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swima::render {
namespace {

// Sum of triangle areas; every triangle must be counter-clockwise.
double CoveredArea(const geom::Polygon& polygon) {
  double area = 0.0;
  for (const auto& t : TriangulatePolygon(polygon)) {
    const double a = geom::SignedArea({polygon[t[0]], polygon[t[1]], polygon[t[2]]});
    EXPECT_GT(a, 0.0);
    area += a;
  }
  return area;
}

TEST(Triangulate, ConvexSquare) {
  const geom::Polygon square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(TriangulatePolygon(square).size(), 2U);
  EXPECT_NEAR(CoveredArea(square), 1.0, 1e-12);
}

TEST(Triangulate, NonConvexLShapeEitherWinding) {
  geom::Polygon l_shape = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(TriangulatePolygon(l_shape).size(), 4U);
  EXPECT_NEAR(CoveredArea(l_shape), 3.0, 1e-12);
  std::reverse(l_shape.begin(), l_shape.end());
  EXPECT_EQ(TriangulatePolygon(l_shape).size(), 4U);
  EXPECT_NEAR(CoveredArea(l_shape), 3.0, 1e-12);
}

TEST(Triangulate, CombAndCircle) {
  // a comb with three teeth: deeply non-convex
  const geom::Polygon comb = {{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1},
                              {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_NEAR(CoveredArea(comb), 5.0 + 3 * 2.0, 1e-12);
  geom::Polygon circle;
  for (int i = 0; i < 200; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 200.0;
    circle.push_back({std::cos(a), std::sin(a)});
  }
  EXPECT_EQ(TriangulatePolygon(circle).size(), 198U);
  EXPECT_NEAR(CoveredArea(circle), 100.0 * std::sin(2.0 * std::numbers::pi / 200.0), 1e-9);
}

TEST(Triangulate, CollinearAndRepeatedVerticesAddNothing) {
  const geom::Polygon square = {{0, 0}, {0.5, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(CoveredArea(square), 1.0, 1e-12);
  EXPECT_LE(TriangulatePolygon(square).size(), 4U);
}

TEST(Triangulate, TooFewVertices) {
  EXPECT_TRUE(TriangulatePolygon({}).empty());
  EXPECT_TRUE(TriangulatePolygon({{0, 0}, {1, 1}}).empty());
  EXPECT_TRUE(TriangulatePolygon({{0, 0}, {1, 1}, {2, 2}}).empty());  // degenerate
}

TEST(Triangulate, SelfIntersectingStillTerminates) {
  const geom::Polygon bowtie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  EXPECT_LE(TriangulatePolygon(bowtie).size(), 2U);
}

}  // namespace
}  // namespace swima::render
