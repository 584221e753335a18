// Small 2-D geometry helpers shared by the mission loader, the world and the planner.
//
// Plain values: a point is a Vec2, a polygon is a vector of vertices (implicitly closed, no
// repeated last vertex). All lengths are metres in the project's APIs, but nothing here
// depends on the unit. Functions never throw; degenerate input (fewer than 3 vertices, zero
// length segments) gives a documented, harmless answer.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace swima::geom {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

using Polygon = std::vector<Vec2>;

struct Box {
  Vec2 min;
  Vec2 max;
};

// --- vector arithmetic -------------------------------------------------------------------
inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(Vec2 a, double s) {
  return {a.x * s, a.y * s};
}
inline Vec2 operator*(double s, Vec2 a) {
  return {a.x * s, a.y * s};
}
inline bool operator==(Vec2 a, Vec2 b) {
  return a.x == b.x && a.y == b.y;
}
inline double Dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
// z component of the 3-D cross product: > 0 when b is counter-clockwise from a.
inline double Cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
double Length(Vec2 a);
double Distance(Vec2 a, Vec2 b);

// --- polygons ----------------------------------------------------------------------------
// Shoelace area: positive for counter-clockwise vertex order, negative for clockwise.
double SignedArea(const Polygon& polygon);
double Area(const Polygon& polygon);  // |SignedArea|
bool IsCounterClockwise(const Polygon& polygon);
// The same polygon in counter-clockwise order (reversed if it was clockwise).
Polygon MakeCounterClockwise(Polygon polygon);
Vec2 Centroid(const Polygon& polygon);  // area centroid; vertex mean if the area is zero
Box BoundingBox(const Polygon& polygon);
double Perimeter(const Polygon& polygon);

// Even-odd point-in-polygon test. Points exactly on an edge may go either way; use
// DistanceToBoundary when a margin matters.
bool PointInPolygon(Vec2 point, const Polygon& polygon);
// Inside, or within `tolerance` of an edge.
bool PointInOrOnPolygon(Vec2 point, const Polygon& polygon, double tolerance = 1e-9);

// --- segments ----------------------------------------------------------------------------
// True when closed segments ab and cd share at least one point (touching and collinear
// overlap count).
bool SegmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
// True when segments ab and cd cross at a single point interior to both (touching at an
// endpoint or collinear overlap does not count).
bool SegmentsCrossProperly(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
double DistanceToSegment(Vec2 point, Vec2 a, Vec2 b);
// Distance from a point to the nearest edge of the polygon (inside or outside).
double DistanceToBoundary(Vec2 point, const Polygon& polygon);

// --- polygon checks ----------------------------------------------------------------------
// Indices (i, j) of the first pair of non-adjacent edges that intersect, where edge i runs
// from vertex i to vertex i+1 (mod n); also reports adjacent edges that fold back onto each
// other. std::nullopt when the polygon is simple. O(n^2).
std::optional<std::pair<std::size_t, std::size_t>> FindSelfIntersection(const Polygon& polygon);
bool IsSimple(const Polygon& polygon);
// True when every point of `inner` lies inside or on `outer`: vertices and edge midpoints
// inside or on it, and no edge of one properly crosses an edge of the other.
bool PolygonWithin(const Polygon& inner, const Polygon& outer);
// True when the two polygons' interiors or boundaries share a point.
bool PolygonsOverlap(const Polygon& a, const Polygon& b);

// The polygon shrunk by `distance` (each edge moved inward, corners mitred). Expects a
// simple counter-clockwise polygon. std::nullopt when the result would not be a simple
// polygon inside the original with every vertex at least ~distance from its edges (the
// polygon is too narrow, or too irregular for a mitred inset).
std::optional<Polygon> InsetPolygon(const Polygon& ccw_polygon, double distance);

// --- shape generators (counter-clockwise output) -------------------------------------------
Polygon MakeRectangle(Vec2 center, double width, double height, double rotation_rad = 0.0);
// Corners replaced by quarter circles of `corner_radius` (clamped to half the shorter side),
// each approximated by `corner_segments` chords.
Polygon MakeRoundedRectangle(Vec2 center, double width, double height, double corner_radius,
                             int corner_segments = 8, double rotation_rad = 0.0);
Polygon MakeEllipse(Vec2 center, double radius_x, double radius_y, int segments = 32,
                    double rotation_rad = 0.0);

}  // namespace swima::geom
