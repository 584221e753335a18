#include "swima/render/triangulate.h"

#include <cmath>

namespace swima::render {
namespace {

double Cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x_m - o.x_m) * (b.y_m - o.y_m) - (a.y_m - o.y_m) * (b.x_m - o.x_m);
}

// Whether p lies inside or on triangle abc (counter-clockwise).
bool InTriangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return Cross(a, b, p) >= 0.0 && Cross(b, c, p) >= 0.0 && Cross(c, a, p) >= 0.0;
}

bool SamePoint(const Point2& a, const Point2& b) {
  return a.x_m == b.x_m && a.y_m == b.y_m;
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> TriangulatePolygon(const Polygon& polygon) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  const std::size_t n = polygon.size();
  if (n < 3) return triangles;
  triangles.reserve(n - 2);

  // signed area decides the winding; clip ears as if counter-clockwise
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    area2 += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  std::vector<std::uint32_t> ring(n);
  for (std::size_t i = 0; i < n; ++i) {
    ring[i] = static_cast<std::uint32_t>(area2 >= 0.0 ? i : n - 1 - i);
  }

  auto at = [&](std::size_t k) -> const Point2& { return polygon[ring[k]]; };
  std::size_t misses = 0;  // consecutive vertices that were not ears
  std::size_t k = 0;
  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    const std::size_t prev = (k + m - 1) % m;
    const std::size_t next = (k + 1) % m;
    const Point2& a = at(prev);
    const Point2& b = at(k);
    const Point2& c = at(next);
    const double turn = Cross(a, b, c);
    bool ear = false;
    if (turn == 0.0 || SamePoint(a, b) || SamePoint(b, c)) {
      // a collinear or repeated vertex: drop it without a triangle when that is harmless
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      misses = 0;
      if (k >= ring.size()) k = 0;
      continue;
    }
    if (turn > 0.0) {
      ear = true;
      for (std::size_t j = 0; j < m && ear; ++j) {
        if (j == prev || j == k || j == next) continue;
        const Point2& p = at(j);
        if (SamePoint(p, a) || SamePoint(p, b) || SamePoint(p, c)) continue;
        if (InTriangle(p, a, b, c)) ear = false;
      }
    }
    if (ear) {
      triangles.push_back({ring[prev], ring[k], ring[next]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      misses = 0;
      if (k >= ring.size()) k = 0;
      continue;
    }
    if (++misses > ring.size()) {
      // no ear left (self-intersecting input): close the rest with a fan
      for (std::size_t j = 1; j + 1 < ring.size(); ++j) {
        triangles.push_back({ring[0], ring[j], ring[j + 1]});
      }
      return triangles;
    }
    k = (k + 1) % ring.size();
  }
  if (ring.size() == 3 && Cross(at(0), at(1), at(2)) != 0.0) {
    triangles.push_back({ring[0], ring[1], ring[2]});
  }
  return triangles;
}

}  // namespace swima::render
