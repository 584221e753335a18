#include "geom/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swima::geom {
namespace {

TEST(Shapes, CounterClockwiseAndSimple) {
  const Polygon r = MakeRoundedRectangle({1, 1}, 2, 1, 0.25, 8);
  EXPECT_TRUE(IsCounterClockwise(r));
  EXPECT_TRUE(IsSimple(r));
  // chords cut the arcs a little short of the true area.
  EXPECT_NEAR(Area(r), 2.0 - (4.0 - std::numbers::pi) * 0.0625, 2e-3);
  EXPECT_LT(Area(r), 2.0 - (4.0 - std::numbers::pi) * 0.0625);
  const Polygon e = MakeEllipse({0, 0}, 2, 1, 256, 0.4);
  EXPECT_TRUE(IsCounterClockwise(e));
  EXPECT_NEAR(Area(e), std::numbers::pi * 2.0, 1e-3);
  // corner radius equal to half the short side: the straight short sides vanish.
  const Polygon stadium = MakeRoundedRectangle({0, 0}, 2, 1, 0.5, 4);
  EXPECT_TRUE(IsSimple(stadium));
}

}  // namespace
}  // namespace swima::geom
