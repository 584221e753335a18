// A pose on the water: position and heading (0 = +x, counter-clockwise positive). SI metres
// and radians. Plain value, header-only.
#pragma once

#include "geom/vec2.h"

namespace swima::geom {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;

  Vec2 position() const { return {x_m, y_m}; }
};

}  // namespace swima::geom
