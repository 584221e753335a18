#include "geom/angle.h"

#include <gtest/gtest.h>

#include <numbers>

namespace swima::geom {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapAngle, HandValues) {
  EXPECT_EQ(WrapAngle(0.5), 0.5);  // exact: nothing to take off
  EXPECT_EQ(WrapAngle(-0.5), -0.5);
  EXPECT_EQ(WrapAngle(kPi), kPi);
  EXPECT_EQ(WrapAngle(-kPi), kPi);  // -pi is outside (-pi, pi]
  EXPECT_NEAR(WrapAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(1.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(2.0 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(WrapAngle(-20.0 * kPi - 0.1), -0.1, 1e-12);
}

TEST(WrapAngle, HalfOpenRangeAndSameDirection) {
  for (int i = -4000; i <= 4000; ++i) {
    const double a = i * 0.0137 * kPi;
    const double w = WrapAngle(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9) << a;
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9) << a;
  }
}

}  // namespace
}  // namespace swima::geom
