#include "geom/line_intervals.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swima::geom {
namespace {

// t range where q + t * k lies in [lo, hi]; nullopt if empty.
std::optional<Interval> Slab(double q, double k, double lo, double hi) {
  if (std::abs(k) < 1e-15) {
    if (q < lo || q > hi) return std::nullopt;
    return Interval{-std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
  }
  double t0 = (lo - q) / k;
  double t1 = (hi - q) / k;
  if (t0 > t1) std::swap(t0, t1);
  return Interval{t0, t1};
}

// t range within r of the point c.
std::optional<Interval> LineDisc(Vec2 origin, Vec2 dir, Vec2 c, double r) {
  const Vec2 w = origin - c;
  const double b = Dot(dir, w);
  const double disc = b * b - (SquaredLength(w) - r * r);
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  return Interval{-b - s, -b + s};
}

}  // namespace

std::vector<Interval> LinePolygonIntervals(const Polygon& polygon, Vec2 origin, Vec2 dir) {
  const Vec2 nrm{-dir.y, dir.x};
  std::vector<double> ts;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const double sa = Dot(nrm, a - origin);
    const double sb = Dot(nrm, b - origin);
    if ((sa > 0.0) != (sb > 0.0)) {
      const Vec2 p = a + (b - a) * (sa / (sa - sb));
      ts.push_back(Dot(dir, p - origin));
    }
  }
  std::sort(ts.begin(), ts.end());
  std::vector<Interval> out;
  for (std::size_t i = 0; i + 1 < ts.size(); i += 2) {
    if (ts[i + 1] > ts[i]) out.push_back({ts[i], ts[i + 1]});
  }
  return out;
}

std::optional<Interval> LineCapsuleInterval(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b, double radius) {
  std::optional<Interval> result;
  auto merge = [&result](const std::optional<Interval>& iv) {
    if (!iv) return;
    if (!result) {
      result = iv;
    } else {
      result->lo = std::min(result->lo, iv->lo);
      result->hi = std::max(result->hi, iv->hi);
    }
  };
  // the two end discs, then the band along the segment
  merge(LineDisc(origin, dir, a, radius));
  merge(LineDisc(origin, dir, b, radius));
  const Vec2 ab = b - a;
  const double len = Length(ab);
  if (len > 1e-12) {
    const Vec2 u = ab / len;
    const Vec2 v{-u.y, u.x};
    const auto s1 = Slab(Dot(u, origin - a), Dot(u, dir), 0.0, len);
    const auto s2 = Slab(Dot(v, origin - a), Dot(v, dir), -radius, radius);
    if (s1 && s2) {
      const Interval iv{std::max(s1->lo, s2->lo), std::min(s1->hi, s2->hi)};
      if (iv.lo <= iv.hi && std::isfinite(iv.lo) && std::isfinite(iv.hi)) merge(iv);
    }
  }
  return result;
}

}  // namespace swima::geom
