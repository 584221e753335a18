#include "mission/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace swima::geom {
namespace {

// sign of the turn a -> b -> c: > 0 left (counter-clockwise), < 0 right, 0 collinear.
double Orientation(Vec2 a, Vec2 b, Vec2 c) {
  return Cross(b - a, c - a);
}

int Sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

// c lies on segment ab, given that a, b, c are collinear.
bool OnSegmentCollinear(Vec2 a, Vec2 b, Vec2 c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

bool BoxesOverlap(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return std::max(std::min(a.x, b.x), std::min(c.x, d.x)) <=
             std::min(std::max(a.x, b.x), std::max(c.x, d.x)) &&
         std::max(std::min(a.y, b.y), std::min(c.y, d.y)) <=
             std::min(std::max(a.y, b.y), std::max(c.y, d.y));
}

Vec2 Rotate(Vec2 v, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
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

double Length(Vec2 a) {
  return std::hypot(a.x, a.y);
}
double Distance(Vec2 a, Vec2 b) {
  return Length(a - b);
}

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

bool SegmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (!BoxesOverlap(a, b, c, d)) return false;
  const int o1 = Sign(Orientation(a, b, c));
  const int o2 = Sign(Orientation(a, b, d));
  const int o3 = Sign(Orientation(c, d, a));
  const int o4 = Sign(Orientation(c, d, b));
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && OnSegmentCollinear(a, b, c)) return true;
  if (o2 == 0 && OnSegmentCollinear(a, b, d)) return true;
  if (o3 == 0 && OnSegmentCollinear(c, d, a)) return true;
  if (o4 == 0 && OnSegmentCollinear(c, d, b)) return true;
  return false;
}

bool SegmentsCrossProperly(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = Sign(Orientation(a, b, c));
  const int o2 = Sign(Orientation(a, b, d));
  const int o3 = Sign(Orientation(c, d, a));
  const int o4 = Sign(Orientation(c, d, b));
  return o1 * o2 < 0 && o3 * o4 < 0;
}

double DistanceToSegment(Vec2 point, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  if (!(len2 > 0.0)) return Distance(point, a);
  const double t = std::clamp(Dot(point - a, ab) / len2, 0.0, 1.0);
  return Distance(point, a + ab * t);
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
      const Box& bi = boxes[i];
      const Box& bj = boxes[j];
      if (bi.max.x < bj.min.x || bj.max.x < bi.min.x || bi.max.y < bj.min.y ||
          bj.max.y < bi.min.y) {
        continue;
      }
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
  const Box ba = BoundingBox(a);
  const Box bb = BoundingBox(b);
  if (ba.max.x < bb.min.x || bb.max.x < ba.min.x || ba.max.y < bb.min.y || bb.max.y < ba.min.y) {
    return false;
  }
  if (PointInPolygon(a[0], b) || PointInPolygon(b[0], a)) return true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (SegmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
    }
  }
  return false;
}

std::optional<Polygon> InsetPolygon(const Polygon& ccw_polygon, double distance) {
  const std::size_t n = ccw_polygon.size();
  if (n < 3 || !(distance >= 0.0) || !std::isfinite(distance)) return std::nullopt;
  if (distance == 0.0) return ccw_polygon;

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
  return out;
}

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
