#include "geom/shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swima::geom {

Polygon MakeRectangle(Vec2 center, double width, double height, double rotation_rad) {
  const double hx = 0.5 * width;
  const double hy = 0.5 * height;
  Polygon out{{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  for (Vec2& p : out) p = center + Rotate(p, rotation_rad);
  return out;
}

Polygon MakeRoundedRectangle(Vec2 center, double width, double height, double corner_radius,
                             int corner_segments, double rotation_rad) {
  const double hx = 0.5 * width;
  const double hy = 0.5 * height;
  const double r = std::clamp(corner_radius, 0.0, std::min(hx, hy));
  const int segments = std::max(corner_segments, 1);
  if (r <= 0.0) return MakeRectangle(center, width, height, rotation_rad);
  // corner centres, counter-clockwise from bottom-right; each arc sweeps a quarter turn.
  const Vec2 centers[4] = {
      {hx - r, -hy + r}, {hx - r, hy - r}, {-hx + r, hy - r}, {-hx + r, -hy + r}};
  Polygon out;
  out.reserve(static_cast<std::size_t>(4 * (segments + 1)));
  for (int c = 0; c < 4; ++c) {
    const double start = -0.5 * std::numbers::pi + 0.5 * std::numbers::pi * c;
    for (int s = 0; s <= segments; ++s) {
      const double a = start + 0.5 * std::numbers::pi * s / segments;
      const Vec2 p = centers[c] + Vec2{r * std::cos(a), r * std::sin(a)};
      // where two arcs meet a side of zero length, skip the duplicate vertex.
      if (!out.empty() && Distance(out.back(), p) < 1e-12 * std::max(1.0, r)) continue;
      out.push_back(p);
    }
  }
  if (out.size() > 1 && Distance(out.front(), out.back()) < 1e-12 * std::max(1.0, r)) {
    out.pop_back();
  }
  for (Vec2& p : out) p = center + Rotate(p, rotation_rad);
  return out;
}

Polygon MakeEllipse(Vec2 center, double radius_x, double radius_y, int segments,
                    double rotation_rad) {
  const int n = std::max(segments, 3);
  Polygon out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    out.push_back(center + Rotate({radius_x * std::cos(a), radius_y * std::sin(a)}, rotation_rad));
  }
  return out;
}

}  // namespace swima::geom
