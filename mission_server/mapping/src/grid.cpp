#include "swima/mapping/grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swima::mapping {
namespace {

constexpr double kMaxCells = 50e6;

}  // namespace

Grid::Grid(const GridDef& def) {
  if (def.region.size() < 3) {
    throw std::invalid_argument("mapping::Grid: the survey region needs at least 3 vertices, got " +
                                std::to_string(def.region.size()));
  }
  if (!std::isfinite(def.cell_m) || def.cell_m <= 0.0) {
    throw std::invalid_argument("mapping::Grid: cell_m must be positive and finite, got " +
                                std::to_string(def.cell_m));
  }
  for (const geom::Vec2& p : def.region) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("mapping::Grid: the survey region has a non-finite vertex");
    }
  }
  // against degenerate (collinear) regions
  const geom::Box box = geom::BoundingBox(def.region);
  const double extent = std::max(box.width(), box.height());
  if (!(2.0 * geom::Area(def.region) > 1e-12 * extent * extent)) {
    throw std::invalid_argument("mapping::Grid: the survey region has no area");
  }
  const double cells = geom::GridOverCellCount(box, def.cell_m);
  if (cells > kMaxCells) {
    throw std::invalid_argument("mapping::Grid: " + std::to_string(cells) +
                                " cells is too many; use a larger cell_m");
  }
  spec_ = geom::GridOver(box, def.cell_m);

  // mask: cell centre inside the region and outside every obstacle
  mask_.assign(spec_.size(), 0);
  for (std::size_t i = 0; i < mask_.size(); ++i) {
    const geom::Vec2 c = CellCentre(i);
    bool in = geom::PointInPolygon(c, def.region);
    for (const geom::Polygon& obstacle : def.obstacles) {
      if (in && geom::PointInPolygon(c, obstacle)) in = false;
    }
    mask_[i] = in ? 1 : 0;
    masked_count_ += in ? 1 : 0;
  }
}

}  // namespace swima::mapping
