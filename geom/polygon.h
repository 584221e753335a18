// Polygons as vertex lists (implicitly closed, no repeated last vertex) and their algorithms:
// area, orientation, containment, distances, self-intersection, inset. Functions never throw;
// degenerate input (fewer than 3 vertices) gives a documented, harmless answer.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "geom/box.h"
#include "geom/segment.h"
#include "geom/vec2.h"

namespace swima::geom {

using Polygon = std::vector<Vec2>;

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

}  // namespace swima::geom
