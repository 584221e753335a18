#include "geom/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/ccw_polygon.h"

namespace swima::geom {
namespace {

// sign of the turn a -> b -> c: > 0 left (counter-clockwise), < 0 right, 0 collinear.
double Orientation(Vec2 a, Vec2 b, Vec2 c) {
  return Cross(b - a, c - a);
}

// intersection of lines p + t u and q + s w; nullopt when (nearly) parallel.
std::optional<Vec2> LineIntersection(Vec2 p, Vec2 u, Vec2 q, Vec2 w) {
  const double denom = Cross(u, w);
  const double scale = Length(u) * Length(w);
  if (!(std::abs(denom) > 1e-12 * scale)) return std::nullopt;
  const double t = Cross(q - p, w) / denom;
  return p + u * t;
}

}  // namespace

double SignedArea(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return 0.0;
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i];
    const Vec2 b = polygon[(i + 1) % n];
    twice_area += Cross(a, b);
  }
  return 0.5 * twice_area;
}

double Area(const Polygon& polygon) {
  return std::abs(SignedArea(polygon));
}

bool IsCounterClockwise(const Polygon& polygon) {
  return SignedArea(polygon) > 0.0;
}

Polygon MakeCounterClockwise(Polygon polygon) {
  if (SignedArea(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

Vec2 Centroid(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n == 0) return {};
  const double area = SignedArea(polygon);
  if (n < 3 || std::abs(area) < 1e-300) {
    Vec2 sum;
    for (const Vec2& p : polygon) sum = sum + p;
    return sum * (1.0 / static_cast<double>(n));
  }
  // shift to the first vertex for accuracy far from the origin.
  const Vec2 o = polygon[0];
  Vec2 acc;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i] - o;
    const Vec2 b = polygon[(i + 1) % n] - o;
    acc = acc + (a + b) * Cross(a, b);
  }
  return o + acc * (1.0 / (6.0 * area));
}

Box BoundingBox(const Polygon& polygon) {
  if (polygon.empty()) return {};
  Box box{polygon[0], polygon[0]};
  for (const Vec2& p : polygon) {
    box.min.x = std::min(box.min.x, p.x);
    box.min.y = std::min(box.min.y, p.y);
    box.max.x = std::max(box.max.x, p.x);
    box.max.y = std::max(box.max.y, p.y);
  }
  return box;
}

double Perimeter(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += Distance(polygon[i], polygon[(i + 1) % n]);
  return sum;
}

bool PointInPolygon(Vec2 point, const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[i];
    const Vec2 b = polygon[j];
    if ((a.y > point.y) != (b.y > point.y)) {
      const double x_cross = a.x + (point.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (point.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool PointInOrOnPolygon(Vec2 point, const Polygon& polygon, double tolerance) {
  return PointInPolygon(point, polygon) || DistanceToBoundary(point, polygon) <= tolerance;
}

double DistanceToBoundary(Vec2 point, const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (n == 1) return Distance(point, polygon[0]);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    best = std::min(best, DistanceToSegment(point, polygon[i], polygon[(i + 1) % n]));
  }
  return best;
}

std::optional<std::pair<std::size_t, std::size_t>> FindSelfIntersection(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return std::nullopt;
  // per-edge bounding boxes, to skip most pairs cheaply.
  std::vector<Box> boxes(n);
  for (std::size_t i = 0; i < n; ++i) boxes[i] = BoundingBox({polygon[i], polygon[(i + 1) % n]});
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i];
    const Vec2 b = polygon[(i + 1) % n];
    // the next edge folding back onto this one (a spike) is an intersection too.
    const std::size_t k = (i + 1) % n;
    const Vec2 c_next = polygon[(k + 1) % n];
    if (Orientation(a, b, c_next) == 0.0 && Dot(b - a, c_next - b) < 0.0) {
      return std::make_pair(std::min(i, k), std::max(i, k));
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertex 0
      if (!BoxesOverlap(boxes[i], boxes[j])) continue;
      if (SegmentsIntersect(a, b, polygon[j], polygon[(j + 1) % n])) return std::make_pair(i, j);
    }
  }
  return std::nullopt;
}

bool IsSimple(const Polygon& polygon) {
  return polygon.size() >= 3 && !FindSelfIntersection(polygon).has_value();
}

bool PolygonWithin(const Polygon& inner, const Polygon& outer) {
  const std::size_t n = inner.size();
  const std::size_t m = outer.size();
  if (n == 0 || m < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = inner[i];
    const Vec2 b = inner[(i + 1) % n];
    if (!PointInOrOnPolygon(a, outer) || !PointInOrOnPolygon((a + b) * 0.5, outer)) return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = inner[i];
    const Vec2 b = inner[(i + 1) % n];
    for (std::size_t j = 0; j < m; ++j) {
      if (SegmentsCrossProperly(a, b, outer[j], outer[(j + 1) % m])) return false;
    }
  }
  return true;
}

bool PolygonsOverlap(const Polygon& a, const Polygon& b) {
  if (a.empty() || b.empty()) return false;
  if (!BoxesOverlap(BoundingBox(a), BoundingBox(b))) return false;
  if (PointInPolygon(a[0], b) || PointInPolygon(b[0], a)) return true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (SegmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
    }
  }
  return false;
}

std::optional<CcwPolygon> InsetPolygon(const CcwPolygon& polygon, double distance) {
  const Polygon& ccw_polygon = polygon.vertices();
  const std::size_t n = ccw_polygon.size();
  if (n < 3 || !(distance >= 0.0) || !std::isfinite(distance)) return std::nullopt;
  if (distance == 0.0) return polygon;

  // one offset line per edge: a point on it, the edge direction.
  struct Line {
    Vec2 point;
    Vec2 direction;
  };
  std::vector<Line> lines;
  lines.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ccw_polygon[i];
    const Vec2 d = ccw_polygon[(i + 1) % n] - a;
    const double len = Length(d);
    if (!(len > 0.0)) continue;  // repeated vertex: drop the empty edge
    const Vec2 inward{-d.y / len, d.x / len};
    lines.push_back({a + inward * distance, d});
  }

  // corners are intersections of consecutive offset lines; an offset edge that comes out
  // reversed has collapsed (a short edge, or a tight arc), so drop it and intersect its
  // neighbours instead, until every edge keeps its direction.
  Polygon out;
  for (int pass = 0; pass < 64; ++pass) {
    const std::size_t k = lines.size();
    if (k < 3) return std::nullopt;
    out.assign(k, Vec2{});
    for (std::size_t i = 0; i < k; ++i) {
      const Line& prev = lines[(i + k - 1) % k];
      const Line& cur = lines[i];
      const auto corner = LineIntersection(prev.point, prev.direction, cur.point, cur.direction);
      out[i] = corner ? *corner : cur.point;
    }
    std::vector<Line> kept;
    kept.reserve(k);
    for (std::size_t i = 0; i < k; ++i) {
      const Vec2 edge = out[(i + 1) % k] - out[i];
      if (Dot(edge, lines[i].direction) > 0.0) kept.push_back(lines[i]);
    }
    if (kept.size() == k) break;
    lines = std::move(kept);
    if (pass == 63) return std::nullopt;
  }

  // accept only a simple, counter-clockwise polygon inside the original, keeping its margin.
  if (!(SignedArea(out) > 0.0) || !IsSimple(out) || !PolygonWithin(out, ccw_polygon)) {
    return std::nullopt;
  }
  for (const Vec2& p : out) {
    if (DistanceToBoundary(p, ccw_polygon) < distance * (1.0 - 1e-6)) return std::nullopt;
  }
  return CcwPolygon(std::move(out));
}

}  // namespace swima::geom
