#include "geom/segment.h"

#include <algorithm>

namespace swima::geom {
namespace {

// sign of the turn a -> b -> c: > 0 left (counter-clockwise), < 0 right, 0 collinear.
int TurnSign(Vec2 a, Vec2 b, Vec2 c) {
  const double v = Cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

// c lies on segment ab, given that a, b, c are collinear.
bool OnSegmentCollinear(Vec2 a, Vec2 b, Vec2 c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

bool SegmentBoxesOverlap(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return std::max(std::min(a.x, b.x), std::min(c.x, d.x)) <=
             std::min(std::max(a.x, b.x), std::max(c.x, d.x)) &&
         std::max(std::min(a.y, b.y), std::min(c.y, d.y)) <=
             std::min(std::max(a.y, b.y), std::max(c.y, d.y));
}

}  // namespace

bool SegmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (!SegmentBoxesOverlap(a, b, c, d)) return false;
  const int o1 = TurnSign(a, b, c);
  const int o2 = TurnSign(a, b, d);
  const int o3 = TurnSign(c, d, a);
  const int o4 = TurnSign(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && OnSegmentCollinear(a, b, c)) return true;
  if (o2 == 0 && OnSegmentCollinear(a, b, d)) return true;
  if (o3 == 0 && OnSegmentCollinear(c, d, a)) return true;
  if (o4 == 0 && OnSegmentCollinear(c, d, b)) return true;
  return false;
}

bool SegmentsCrossProperly(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return TurnSign(a, b, c) * TurnSign(a, b, d) < 0 && TurnSign(c, d, a) * TurnSign(c, d, b) < 0;
}

double DistanceToSegment(Vec2 point, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  if (!(len2 > 0.0)) return Distance(point, a);
  const double t = std::clamp(Dot(point - a, ab) / len2, 0.0, 1.0);
  return Distance(point, a + ab * t);
}

}  // namespace swima::geom
