#include "geom/grid_spec.h"

#include <algorithm>
#include <cmath>

namespace swima::geom {
namespace {

// floor(v) as an int, clamped far outside any grid (and NaN to the low end)
int FloorToInt(double v) {
  if (!(v > -1e9)) return -1000000000;
  if (v > 1e9) return 1000000000;
  return static_cast<int>(std::floor(v));
}

double CellsAlong(double side_m, double cell_m) {
  return std::max(1.0, std::ceil(side_m / cell_m - 1e-9));
}

}  // namespace

int GridSpec::ColumnOf(double x_m) const {
  return FloorToInt((x_m - origin.x) / cell_m);
}

int GridSpec::RowOf(double y_m) const {
  return FloorToInt((y_m - origin.y) / cell_m);
}

std::optional<std::size_t> GridSpec::CellAt(Vec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  const double fx = (p.x - origin.x) / cell_m;
  const double fy = (p.y - origin.y) / cell_m;
  if (fx < 0.0 || fy < 0.0 || fx >= nx || fy >= ny) return std::nullopt;
  return Index(static_cast<int>(fx), static_cast<int>(fy));
}

GridSpec GridOver(const Box& box, double cell_m) {
  return {box.min, cell_m, static_cast<int>(CellsAlong(box.width(), cell_m)),
          static_cast<int>(CellsAlong(box.height(), cell_m))};
}

double GridOverCellCount(const Box& box, double cell_m) {
  return CellsAlong(box.width(), cell_m) * CellsAlong(box.height(), cell_m);
}

}  // namespace swima::geom
