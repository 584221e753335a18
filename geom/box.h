// An axis-aligned box: the corners of least and greatest coordinates. Header-only.
#pragma once

#include "geom/vec2.h"

namespace swima::geom {

struct Box {
  Vec2 min;
  Vec2 max;

  double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
};

// True when the closed boxes share a point.
inline bool BoxesOverlap(const Box& a, const Box& b) {
  return !(a.max.x < b.min.x || b.max.x < a.min.x || a.max.y < b.min.y || b.max.y < a.min.y);
}

}  // namespace swima::geom
