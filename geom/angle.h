// Angles: the one wrap of the project. Pi is std::numbers::pi (<numbers>); nothing writes
// its digits by hand.
#pragma once

#include <cmath>
#include <numbers>

namespace swima::geom {

// The angle wrapped to (-pi, pi]. std::remainder is exact (IEEE 754 remainder), so the
// result differs from the input by a multiple of the double nearest 2 pi and nothing else.
inline double WrapAngle(double angle_rad) {
  const double a = std::remainder(angle_rad, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace swima::geom
