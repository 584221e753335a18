#include "swima/mapping/grid.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "test_fields.h"

namespace swima::mapping {
namespace {

using test::Rectangle;

TEST(Grid, CoversTheBoundingBox) {
  GridDef def;
  def.region = Rectangle(-1.0, 2.0, 1.5, 3.7);  // 2.5 x 1.7 m
  def.cell_m = 0.05;
  const Grid g(def);
  EXPECT_EQ(g.nx(), 50);
  EXPECT_EQ(g.ny(), 34);
  EXPECT_DOUBLE_EQ(g.origin_x_m(), -1.0);
  EXPECT_DOUBLE_EQ(g.origin_y_m(), 2.0);
  EXPECT_EQ(g.masked_count(), g.size());
  EXPECT_EQ(*g.CellAt({-1.0, 2.0}), 0U);
  EXPECT_EQ(*g.CellAt({-0.97, 2.06}), g.Index(0, 1));
  EXPECT_FALSE(g.CellAt({1.5, 3.0}).has_value());  // the upper edge is outside
  EXPECT_FALSE(g.CellAt({-1.01, 3.0}).has_value());
  const geom::Vec2 c = g.CellCentre(g.Index(3, 2));
  EXPECT_NEAR(c.x, -1.0 + 0.175, 1e-12);
  EXPECT_NEAR(c.y, 2.0 + 0.125, 1e-12);
  EXPECT_EQ(g.Ix(g.Index(7, 9)), 7);
  EXPECT_EQ(g.Iy(g.Index(7, 9)), 9);
}

TEST(Grid, MasksTheRegionAndItsObstacles) {
  // an L: the 1 x 1 m square without its upper-right quarter, a 0.2 m rock in the lower left
  GridDef def;
  def.region = {{0, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}};
  def.obstacles = {Rectangle(0.1, 0.1, 0.3, 0.3)};
  def.cell_m = 0.1;
  const Grid g(def);
  ASSERT_EQ(g.size(), 100U);
  EXPECT_EQ(g.masked_count(), 75U - 4U);
  EXPECT_TRUE(g.Masked(*g.CellAt({0.75, 0.25})));
  EXPECT_FALSE(g.Masked(*g.CellAt({0.75, 0.75})));  // the missing quarter
  EXPECT_FALSE(g.Masked(*g.CellAt({0.15, 0.25})));  // the rock
  EXPECT_TRUE(g.Masked(*g.CellAt({0.35, 0.25})));
}

TEST(Grid, RejectsBadDefinitions) {
  GridDef def;
  def.region = {{0, 0}, {1, 0}};
  EXPECT_THROW(Grid{def}, std::invalid_argument);
  def.region = Rectangle(0, 0, 1, 1);
  def.cell_m = 0.0;
  EXPECT_THROW(Grid{def}, std::invalid_argument);
  def.cell_m = 1e-5;  // 1e10 cells
  EXPECT_THROW(Grid{def}, std::invalid_argument);
  def.cell_m = 0.1;
  def.region = {{0, 0}, {1, 1}, {2, 2}};  // no area
  EXPECT_THROW(Grid{def}, std::invalid_argument);
}

}  // namespace
}  // namespace swima::mapping
