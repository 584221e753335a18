// A polygon that is counter-clockwise by construction: its only constructors orient the
// vertices they are given, and nothing can change them afterwards. The mission's pond, its
// obstacles and its survey region, and the planner's pond snapshot hold this type, so code
// that needs an orientation (insets, clipping, lane intervals) never has to trust a comment.
// It reads as a `const Polygon&` wherever one is expected.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <utility>

#include "geom/polygon.h"

namespace swima::geom {

class CcwPolygon {
 public:
  CcwPolygon() = default;  // empty: no vertices, no orientation to keep
  explicit CcwPolygon(Polygon vertices) : vertices_(MakeCounterClockwise(std::move(vertices))) {}
  CcwPolygon(std::initializer_list<Vec2> vertices) : CcwPolygon(Polygon(vertices)) {}

  const Polygon& vertices() const { return vertices_; }
  operator const Polygon&() const { return vertices_; }  // NOLINT: reads as a Polygon

  std::size_t size() const { return vertices_.size(); }
  bool empty() const { return vertices_.empty(); }
  const Vec2& operator[](std::size_t i) const { return vertices_[i]; }
  Polygon::const_iterator begin() const { return vertices_.begin(); }
  Polygon::const_iterator end() const { return vertices_.end(); }

  friend bool operator==(const CcwPolygon&, const CcwPolygon&) = default;

 private:
  Polygon vertices_;
};

// The polygon shrunk by `distance` (each edge moved inward, corners mitred). std::nullopt
// when the result would not be a simple polygon inside the original with every vertex at
// least ~distance from its edges (the polygon is too narrow, or too irregular for a mitred
// inset). Defined in polygon.cpp.
std::optional<CcwPolygon> InsetPolygon(const CcwPolygon& polygon, double distance);

}  // namespace swima::geom
