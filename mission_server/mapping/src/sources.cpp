#include "swima/mapping/sources.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swima::mapping {
namespace {

// Least-squares quadratic v = c0 + c1 dx + c2 dy + c3 dx^2 + c4 dx dy + c5 dy^2 over the 3 x 3
// cells around (ix, iy) (offsets in cells); refines `e` in place when the fit has a maximum
// within one cell.
void RefineByQuadratic(const Grid& grid, const std::vector<double>& mean, int ix, int iy,
                       double background, SourceEstimate& e) {
  if (ix < 1 || iy < 1 || ix > grid.nx() - 2 || iy > grid.ny() - 2) return;
  Eigen::Matrix<double, 9, 6> design;
  Eigen::Matrix<double, 9, 1> v;
  int r = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx, ++r) {
      design.row(r) << 1.0, dx, dy, dx * dx, dx * dy, dy * dy;
      v(r) = mean[grid.Index(ix + dx, iy + dy)];
    }
  }
  const Eigen::Matrix<double, 6, 1> c = design.colPivHouseholderQr().solve(v);
  Eigen::Matrix2d hessian;
  hessian << 2.0 * c(3), c(4), c(4), 2.0 * c(5);
  const Eigen::Vector2d gradient(c(1), c(2));
  // a maximum: negative definite Hessian
  if (!(hessian(0, 0) < 0.0 && hessian.determinant() > 0.0)) return;
  const Eigen::Vector2d offset = -hessian.inverse() * gradient;
  if (!(std::abs(offset.x()) <= 1.0 && std::abs(offset.y()) <= 1.0)) return;
  const double peak = c(0) + c(1) * offset.x() + c(2) * offset.y() +
                      c(3) * offset.x() * offset.x() + c(4) * offset.x() * offset.y() +
                      c(5) * offset.y() * offset.y();
  const double cell = grid.cell_m();
  const geom::Vec2 centre = grid.CellCentre(ix, iy);
  e.x_m = centre.x + offset.x() * cell;
  e.y_m = centre.y + offset.y() * cell;
  e.peak_value = peak;
  e.strength = peak - background;
  // a Gaussian of strength S and spread s has curvature -S / s^2 at its peak
  const double curvature = 0.5 * hessian.trace() / (cell * cell);
  if (e.strength > 0.0 && curvature < 0.0) e.spread_m = std::sqrt(e.strength / -curvature);
}

}  // namespace

std::vector<SourceEstimate> EstimateSources(const Grid& grid, const FieldEstimate& estimate,
                                            const SourceParams& params) {
  const std::vector<double>& mean = estimate.mean;
  if (mean.size() != grid.size()) {
    throw std::invalid_argument("mapping::EstimateSources: the estimate has " +
                                std::to_string(mean.size()) + " cells, the grid " +
                                std::to_string(grid.size()));
  }
  const double bg = estimate.background;
  double peak = -INFINITY;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    if (grid.Masked(i) && std::isfinite(mean[i])) peak = std::max(peak, mean[i]);
  }
  if (!std::isfinite(peak)) return {};
  const double threshold =
      std::max(bg + params.threshold_fraction * (peak - bg), bg + params.min_strength);

  // local maxima over the masked 8-neighbourhood (ties broken by index)
  std::vector<std::size_t> candidates;
  for (int iy = 0; iy < grid.ny(); ++iy) {
    for (int ix = 0; ix < grid.nx(); ++ix) {
      const std::size_t i = grid.Index(ix, iy);
      const double v = mean[i];
      if (!grid.Masked(i) || !(v >= threshold)) continue;
      bool is_max = true;
      for (int dy = -1; dy <= 1 && is_max; ++dy) {
        for (int dx = -1; dx <= 1 && is_max; ++dx) {
          const int jx = ix + dx, jy = iy + dy;
          if ((dx == 0 && dy == 0) || jx < 0 || jy < 0 || jx >= grid.nx() || jy >= grid.ny()) {
            continue;
          }
          const std::size_t j = grid.Index(jx, jy);
          if (!grid.Masked(j)) continue;
          if (mean[j] > v || (mean[j] == v && j < i)) is_max = false;
        }
      }
      if (is_max) candidates.push_back(i);
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [&](std::size_t a, std::size_t b) { return mean[a] > mean[b]; });

  // non-maximum suppression, then the refinement
  std::vector<SourceEstimate> out;
  for (std::size_t i : candidates) {
    if (out.size() >= params.max_sources) break;
    const geom::Vec2 c = grid.CellCentre(i);
    bool suppressed = false;
    for (const SourceEstimate& e : out) {
      if (geom::Distance(c, grid.CellCentre(e.cell)) < params.suppression_radius_m)
        suppressed = true;
    }
    if (suppressed) continue;
    SourceEstimate e;
    e.x_m = c.x;
    e.y_m = c.y;
    e.peak_value = mean[i];
    e.strength = mean[i] - bg;
    e.cell = i;
    RefineByQuadratic(grid, mean, grid.Ix(i), grid.Iy(i), bg, e);
    out.push_back(e);
  }
  std::stable_sort(out.begin(), out.end(), [](const SourceEstimate& a, const SourceEstimate& b) {
    return a.strength > b.strength;
  });
  return out;
}

}  // namespace swima::mapping
