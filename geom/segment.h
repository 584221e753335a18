// Line segments: the closed segment from a to b. Functions never throw; a zero-length segment
// is its one point.
#pragma once

#include "geom/vec2.h"

namespace swima::geom {

struct Segment {
  Vec2 a;
  Vec2 b;
};

// True when closed segments ab and cd share at least one point (touching and collinear
// overlap count).
bool SegmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
// True when segments ab and cd cross at a single point interior to both (touching at an
// endpoint or collinear overlap does not count).
bool SegmentsCrossProperly(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
double DistanceToSegment(Vec2 point, Vec2 a, Vec2 b);

}  // namespace swima::geom
