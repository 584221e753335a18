#include "geom/grid_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swima::geom {
namespace {

TEST(GridSpec, CoversTheBoxWithWholeCells) {
  const GridSpec g = GridOver({{-1.0, 2.0}, {1.4, 3.6}}, 0.05);  // 2.4 m x 1.6 m
  EXPECT_EQ(g.nx, 48);  // 2.4 / 0.05 = 48.000000000000007 in doubles: still 48 cells
  EXPECT_EQ(g.ny, 32);
  EXPECT_EQ(g.size(), 48u * 32u);
  EXPECT_EQ(g.origin, (Vec2{-1.0, 2.0}));
  const GridSpec part = GridOver({{0, 0}, {1.01, 0.2}}, 0.1);
  EXPECT_EQ(part.nx, 11);  // a partial last cell still counts
  EXPECT_EQ(part.ny, 2);
  const GridSpec flat = GridOver({{0, 0}, {1, 0}}, 0.5);
  EXPECT_EQ(flat.ny, 1);  // at least one cell each way
}

TEST(GridSpec, IndexAndCentreRoundTrip) {
  const GridSpec g{{10.0, -5.0}, 0.25, 7, 3};
  EXPECT_EQ(g.Index(0, 0), 0u);
  EXPECT_EQ(g.Index(6, 0), 6u);
  EXPECT_EQ(g.Index(0, 1), 7u);  // rows of nx, the lowest first
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g.Index(g.Ix(i), g.Iy(i)), i);
    EXPECT_EQ(g.CellAt(g.CellCentre(i)), i);
  }
  EXPECT_EQ(g.CellCentre(2, 1), (Vec2{10.625, -4.625}));
}

TEST(GridSpec, PointsOutsideHaveNoCell) {
  const GridSpec g{{0.0, 0.0}, 1.0, 4, 2};
  EXPECT_EQ(g.CellAt({3.999, 1.999}), g.Index(3, 1));
  EXPECT_FALSE(g.CellAt({4.0, 0.5}).has_value());  // the high edges are open
  EXPECT_FALSE(g.CellAt({0.5, -1e-12}).has_value());
  EXPECT_FALSE(g.CellAt({std::numeric_limits<double>::quiet_NaN(), 0.5}).has_value());
  EXPECT_EQ(g.ColumnOf(-0.5), -1);  // unclamped
  EXPECT_EQ(g.RowOf(7.5), 7);
  EXPECT_EQ(g.ColumnOf(std::numeric_limits<double>::quiet_NaN()), -1000000000);
  EXPECT_EQ(g.ColumnOf(1e300), 1000000000);
}

}  // namespace
}  // namespace swima::geom
