// An axis-aligned box: the corners of least and greatest coordinates. Header-only.
#pragma once

#include <algorithm>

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

// The box grown by `margin` on every side (shrunk for a negative margin).
inline Box GrowBox(const Box& box, double margin) {
  return {box.min - Vec2{margin, margin}, box.max + Vec2{margin, margin}};
}

// The smallest box holding both.
inline Box BoxUnion(const Box& a, const Box& b) {
  return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y)},
          {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y)}};
}

// The common part; min > max on some axis when the boxes do not overlap.
inline Box BoxIntersection(const Box& a, const Box& b) {
  return {{std::max(a.min.x, b.min.x), std::max(a.min.y, b.min.y)},
          {std::min(a.max.x, b.max.x), std::min(a.max.y, b.max.y)}};
}

}  // namespace swima::geom
