#include "swima/render/triangulate.h"

#include <cmath>

namespace swima::render {
namespace {

// sign of the turn o -> a -> b: > 0 left (counter-clockwise)
double Cross(const geom::Vec2& o, const geom::Vec2& a, const geom::Vec2& b) {
  return geom::Cross(a - o, b - o);
}

// Whether p lies inside or on triangle abc (counter-clockwise).
bool InTriangle(const geom::Vec2& p, const geom::Vec2& a, const geom::Vec2& b,
                const geom::Vec2& c) {
  return Cross(a, b, p) >= 0.0 && Cross(b, c, p) >= 0.0 && Cross(c, a, p) >= 0.0;
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> TriangulatePolygon(const geom::Polygon& polygon) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  const std::size_t n = polygon.size();
  if (n < 3) return triangles;
  triangles.reserve(n - 2);

  // signed area decides the winding; clip ears as if counter-clockwise
  const double area = geom::SignedArea(polygon);
  std::vector<std::uint32_t> ring(n);
  for (std::size_t i = 0; i < n; ++i) {
    ring[i] = static_cast<std::uint32_t>(area >= 0.0 ? i : n - 1 - i);
  }

  auto at = [&](std::size_t k) -> const geom::Vec2& { return polygon[ring[k]]; };
  std::size_t misses = 0;  // consecutive vertices that were not ears
  std::size_t k = 0;
  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    const std::size_t prev = (k + m - 1) % m;
    const std::size_t next = (k + 1) % m;
    const geom::Vec2& a = at(prev);
    const geom::Vec2& b = at(k);
    const geom::Vec2& c = at(next);
    const double turn = Cross(a, b, c);
    bool ear = false;
    if (turn == 0.0 || a == b || b == c) {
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
        const geom::Vec2& p = at(j);
        if (p == a || p == b || p == c) continue;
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
