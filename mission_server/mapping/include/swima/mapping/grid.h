// The mapping grid: square cells over the survey region's bounding box, with a mask of the
// cells that belong to the survey (centre inside the region and outside every obstacle).
// Cell (ix, iy) covers [origin_x_m + ix * cell_m, origin_x_m + (ix + 1) * cell_m) x
// [origin_y_m + iy * cell_m, ...); its index is iy * nx + ix, iy = 0 the lowest row (the
// layout of swima::render::FieldGrid, so a grid of values can be drawn as it is).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "swima/mapping/geometry.h"

namespace swima::mapping {

struct GridDef {
  Polygon region;                  // the survey region (at least 3 vertices)
  std::vector<Polygon> obstacles;  // islands, rocks: their cells are left out of the mask
  double cell_m = 0.05;
};

// Immutable after construction; cheap to copy (a few vectors of nx * ny bytes).
class Grid {
 public:
  // Throws std::invalid_argument when the region has fewer than 3 vertices, a non-finite
  // vertex or no area, when cell_m is not positive and finite, or when the grid would exceed
  // 50 million cells.
  explicit Grid(const GridDef& def);

  double origin_x_m() const { return origin_x_m_; }
  double origin_y_m() const { return origin_y_m_; }
  double cell_m() const { return cell_m_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::size_t size() const { return mask_.size(); }

  std::size_t Index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(ix);
  }
  int Ix(std::size_t index) const {
    return static_cast<int>(index % static_cast<std::size_t>(nx_));
  }
  int Iy(std::size_t index) const {
    return static_cast<int>(index / static_cast<std::size_t>(nx_));
  }
  Point CellCentre(std::size_t index) const;
  Point CellCentre(int ix, int iy) const;

  // The cell that holds a point of the bounding box, or nothing outside it (or non-finite).
  std::optional<std::size_t> CellAt(Point p) const;
  // Cell column / row of a coordinate, unclamped (floor((x - origin) / cell)).
  int ColumnOf(double x_m) const;
  int RowOf(double y_m) const;

  bool Masked(std::size_t index) const { return mask_[index] != 0; }
  const std::vector<std::uint8_t>& mask() const { return mask_; }
  std::size_t masked_count() const { return masked_count_; }

 private:
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double cell_m_ = 0.05;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint8_t> mask_;
  std::size_t masked_count_ = 0;
};

}  // namespace swima::mapping
