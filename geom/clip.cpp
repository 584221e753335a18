#include "geom/clip.h"

namespace swima::geom {

Polygon ClipHalfPlane(const Polygon& polygon, Vec2 normal, double offset) {
  Polygon out;
  const std::size_t n = polygon.size();
  out.reserve(n + 4);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const double da = Dot(normal, a) - offset;
    const double db = Dot(normal, b) - offset;
    if (da <= 0.0) out.push_back(a);
    if ((da <= 0.0) != (db <= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

Polygon ClipConvex(const Polygon& subject, const Polygon& convex_ccw) {
  Polygon out = subject;
  const std::size_t n = convex_ccw.size();
  for (std::size_t i = 0; i < n && !out.empty(); ++i) {
    const Vec2& a = convex_ccw[i];
    const Vec2 e = convex_ccw[(i + 1) % n] - a;
    const Vec2 outward{e.y, -e.x};
    out = ClipHalfPlane(out, outward, Dot(outward, a));
  }
  return out;
}

}  // namespace swima::geom
