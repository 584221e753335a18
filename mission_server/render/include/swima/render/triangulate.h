// Polygon triangulation by ear clipping, for filling ponds and obstacles that are not convex.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "swima/render/scene.h"

namespace swima::render {

// Triangles as index triples into `polygon`, each counter-clockwise in world coordinates.
// A simple polygon of n >= 3 vertices (either winding) gives n - 2 triangles, fewer when it
// has repeated or collinear vertices (they add none). When ear clipping gets stuck (a
// self-intersecting polygon) the rest is closed with a fan. Fewer than 3 vertices give none.
std::vector<std::array<std::uint32_t, 3>> TriangulatePolygon(const geom::Polygon& polygon);

}  // namespace swima::render
