#include "swima/mapping/grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swima::mapping {
namespace {

constexpr double kMaxCells = 50e6;

}  // namespace

Grid::Grid(const GridDef& def) : cell_m_(def.cell_m) {
  if (def.region.size() < 3) {
    throw std::invalid_argument("mapping::Grid: the survey region needs at least 3 vertices, got " +
                                std::to_string(def.region.size()));
  }
  if (!std::isfinite(def.cell_m) || def.cell_m <= 0.0) {
    throw std::invalid_argument("mapping::Grid: cell_m must be positive and finite, got " +
                                std::to_string(def.cell_m));
  }
  double min_x = def.region[0].x_m, max_x = min_x;
  double min_y = def.region[0].y_m, max_y = min_y;
  for (const Point& p : def.region) {
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) {
      throw std::invalid_argument("mapping::Grid: the survey region has a non-finite vertex");
    }
    min_x = std::min(min_x, p.x_m);
    max_x = std::max(max_x, p.x_m);
    min_y = std::min(min_y, p.y_m);
    max_y = std::max(max_y, p.y_m);
  }
  // shoelace area, against degenerate (collinear) regions
  double twice_area = 0.0;
  for (std::size_t i = 0, j = def.region.size() - 1; i < def.region.size(); j = i++) {
    twice_area += def.region[j].x_m * def.region[i].y_m - def.region[i].x_m * def.region[j].y_m;
  }
  const double extent = std::max(max_x - min_x, max_y - min_y);
  if (!(std::abs(twice_area) > 1e-12 * extent * extent)) {
    throw std::invalid_argument("mapping::Grid: the survey region has no area");
  }
  const double nx = std::max(1.0, std::ceil((max_x - min_x) / cell_m_ - 1e-9));
  const double ny = std::max(1.0, std::ceil((max_y - min_y) / cell_m_ - 1e-9));
  if (nx * ny > kMaxCells) {
    throw std::invalid_argument("mapping::Grid: " + std::to_string(nx) + " x " +
                                std::to_string(ny) + " cells is too many; use a larger cell_m");
  }
  origin_x_m_ = min_x;
  origin_y_m_ = min_y;
  nx_ = static_cast<int>(nx);
  ny_ = static_cast<int>(ny);

  // mask: cell centre inside the region and outside every obstacle
  mask_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
  for (std::size_t i = 0; i < mask_.size(); ++i) {
    const Point c = CellCentre(i);
    bool in = Contains(def.region, c);
    for (const Polygon& obstacle : def.obstacles) {
      if (in && Contains(obstacle, c)) in = false;
    }
    mask_[i] = in ? 1 : 0;
    masked_count_ += in ? 1 : 0;
  }
}

Point Grid::CellCentre(int ix, int iy) const {
  return {origin_x_m_ + (ix + 0.5) * cell_m_, origin_y_m_ + (iy + 0.5) * cell_m_};
}

Point Grid::CellCentre(std::size_t index) const {
  return CellCentre(Ix(index), Iy(index));
}

namespace {

// floor(v) as an int, clamped far outside any grid (and NaN to the low end)
int FloorToInt(double v) {
  if (!(v > -1e9)) return -1000000000;
  if (v > 1e9) return 1000000000;
  return static_cast<int>(std::floor(v));
}

}  // namespace

int Grid::ColumnOf(double x_m) const {
  return FloorToInt((x_m - origin_x_m_) / cell_m_);
}

int Grid::RowOf(double y_m) const {
  return FloorToInt((y_m - origin_y_m_) / cell_m_);
}

std::optional<std::size_t> Grid::CellAt(Point p) const {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) return std::nullopt;
  const double fx = (p.x_m - origin_x_m_) / cell_m_;
  const double fy = (p.y_m - origin_y_m_) / cell_m_;
  if (fx < 0.0 || fy < 0.0 || fx >= nx_ || fy >= ny_) return std::nullopt;
  return Index(static_cast<int>(fx), static_cast<int>(fy));
}

}  // namespace swima::mapping
