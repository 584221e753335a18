// The mapping grid: a geom::GridSpec over the survey region's bounding box (the layout of
// swima::render::FieldGrid, so a grid of values can be drawn as it is), with a mask of the
// cells that belong to the survey (centre inside the region and outside every obstacle).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "geom/grid_spec.h"
#include "geom/polygon.h"

namespace swima::mapping {

struct GridDef {
  geom::Polygon region;                  // the survey region (at least 3 vertices)
  std::vector<geom::Polygon> obstacles;  // islands, rocks: their cells are left out of the mask
  double cell_m = 0.05;
};

// Immutable after construction; cheap to copy (a few vectors of nx * ny bytes).
class Grid {
 public:
  // Throws std::invalid_argument when the region has fewer than 3 vertices, a non-finite
  // vertex or no area, when cell_m is not positive and finite, or when the grid would exceed
  // 50 million cells.
  explicit Grid(const GridDef& def);

  // The cells' layout; the accessors below read it (geom::GridSpec says what each does).
  const geom::GridSpec& spec() const { return spec_; }
  double origin_x_m() const { return spec_.origin.x; }
  double origin_y_m() const { return spec_.origin.y; }
  double cell_m() const { return spec_.cell_m; }
  int nx() const { return spec_.nx; }
  int ny() const { return spec_.ny; }
  std::size_t size() const { return mask_.size(); }
  std::size_t Index(int ix, int iy) const { return spec_.Index(ix, iy); }
  int Ix(std::size_t index) const { return spec_.Ix(index); }
  int Iy(std::size_t index) const { return spec_.Iy(index); }
  geom::Vec2 CellCentre(std::size_t index) const { return spec_.CellCentre(index); }
  geom::Vec2 CellCentre(int ix, int iy) const { return spec_.CellCentre(ix, iy); }
  std::optional<std::size_t> CellAt(geom::Vec2 p) const { return spec_.CellAt(p); }
  int ColumnOf(double x_m) const { return spec_.ColumnOf(x_m); }
  int RowOf(double y_m) const { return spec_.RowOf(y_m); }

  bool Masked(std::size_t index) const { return mask_[index] != 0; }
  const std::vector<std::uint8_t>& mask() const { return mask_; }
  std::size_t masked_count() const { return masked_count_; }

 private:
  geom::GridSpec spec_;
  std::vector<std::uint8_t> mask_;
  std::size_t masked_count_ = 0;
};

}  // namespace swima::mapping
