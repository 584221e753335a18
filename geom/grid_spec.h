// A regular grid of square cells: the layout shared by the mapping grid, the renderer's field
// grid, the survey's coverage grid and the planner's pond grid. Cell (ix, iy) covers
// [origin.x + ix * cell_m, origin.x + (ix + 1) * cell_m) x [origin.y + iy * cell_m, ...);
// its index is iy * nx + ix, iy = 0 the lowest row (smallest y). Plain value.
#pragma once

#include <cstddef>
#include <optional>

#include "geom/box.h"
#include "geom/vec2.h"

namespace swima::geom {

struct GridSpec {
  Vec2 origin;  // the low corner of cell (0, 0)
  double cell_m = 1.0;
  int nx = 0;
  int ny = 0;

  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  std::size_t Index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) +
           static_cast<std::size_t>(ix);
  }
  int Ix(std::size_t index) const { return static_cast<int>(index % static_cast<std::size_t>(nx)); }
  int Iy(std::size_t index) const { return static_cast<int>(index / static_cast<std::size_t>(nx)); }
  Vec2 CellCentre(int ix, int iy) const {
    return {origin.x + (ix + 0.5) * cell_m, origin.y + (iy + 0.5) * cell_m};
  }
  Vec2 CellCentre(std::size_t index) const { return CellCentre(Ix(index), Iy(index)); }
  // Cell column / row of a coordinate, unclamped: floor((x - origin.x) / cell_m), held within
  // +-1e9 (NaN to the low end).
  int ColumnOf(double x_m) const;
  int RowOf(double y_m) const;
  // The cell that holds a point of the grid's box, or nothing outside it (or non-finite).
  std::optional<std::size_t> CellAt(Vec2 p) const;
};

// The grid of `cell_m` cells from box.min that covers the box: at least one cell each way,
// ceil(side / cell_m) cells, a side within 1e-9 cells of a whole number taking that number
// (2.4 m of 0.05 m cells is 48, not 49 from 48.000000000000007). cell_m must be positive.
GridSpec GridOver(const Box& box, double cell_m);
// nx * ny of GridOver(box, cell_m), in a double: a check against too many cells before
// making the grid (no int overflow for any box).
double GridOverCellCount(const Box& box, double cell_m);

}  // namespace swima::geom
