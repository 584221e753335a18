#include "swima/mapping/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace swima::mapping {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void RequireCellCount(const Grid& grid, std::size_t n, const char* what, const char* where) {
  if (n != grid.size()) {
    throw std::invalid_argument(std::string("mapping::") + where + ": " + what + " has " +
                                std::to_string(n) + " values, the grid " +
                                std::to_string(grid.size()) + " cells");
  }
}

}  // namespace

double Rmse(const Grid& grid, std::span<const double> estimate, std::span<const double> truth) {
  RequireCellCount(grid, estimate.size(), "the estimate", "Rmse");
  RequireCellCount(grid, truth.size(), "the truth", "Rmse");
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!grid.Masked(i)) continue;
    const double d = estimate[i] - truth[i];
    sum += d * d;
    ++n;
  }
  return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : kNaN;
}

double NormalisedRmse(const Grid& grid, std::span<const double> estimate,
                      std::span<const double> truth) {
  const double rmse = Rmse(grid, estimate, truth);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!grid.Masked(i)) continue;
    lo = std::min(lo, truth[i]);
    hi = std::max(hi, truth[i]);
  }
  return hi > lo ? rmse / (hi - lo) : kNaN;
}

CoverageMap::CoverageMap(Grid grid, double swath_m)
    : grid_(std::move(grid)), swath_m_(swath_m), covered_(grid_.size(), 0) {
  if (!std::isfinite(swath_m) || swath_m < 0.0) {
    throw std::invalid_argument("mapping::CoverageMap: swath_m must be >= 0 and finite, got " +
                                std::to_string(swath_m));
  }
}

void CoverageMap::Add(geom::Vec2 p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
  const double r = 0.5 * swath_m_;
  const double r2 = r * r;
  // centres within r: columns whose centre x is in [x - r, x + r]
  const double cell = grid_.cell_m();
  const int ix0 = std::max(0, grid_.ColumnOf(p.x - r - 0.5 * cell));
  const int ix1 = std::min(grid_.nx() - 1, grid_.ColumnOf(p.x + r + 0.5 * cell));
  const int iy0 = std::max(0, grid_.RowOf(p.y - r - 0.5 * cell));
  const int iy1 = std::min(grid_.ny() - 1, grid_.RowOf(p.y + r + 0.5 * cell));
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const std::size_t i = grid_.Index(ix, iy);
      if (covered_[i]) continue;
      const geom::Vec2 c = grid_.CellCentre(ix, iy);
      const double dx = c.x - p.x, dy = c.y - p.y;
      if (dx * dx + dy * dy > r2) continue;
      covered_[i] = 1;
      if (grid_.Masked(i)) ++covered_masked_;
    }
  }
}

double CoverageMap::Fraction() const {
  if (grid_.masked_count() == 0) return kNaN;
  return static_cast<double>(covered_masked_) / static_cast<double>(grid_.masked_count());
}

double CoverageFraction(const Grid& grid, std::span<const geom::Vec2> positions, double swath_m) {
  CoverageMap map(grid, swath_m);
  for (const geom::Vec2& p : positions) map.Add(p);
  return map.Fraction();
}

double CoverageFraction(const Grid& grid, std::span<const Sample> samples, double swath_m) {
  CoverageMap map(grid, swath_m);
  for (const Sample& s : samples) map.Add({s.x_m, s.y_m});
  return map.Fraction();
}

std::vector<double> SourceErrors(std::span<const geom::Vec2> true_sources,
                                 std::span<const SourceEstimate> estimates) {
  std::vector<double> errors;
  errors.reserve(true_sources.size());
  for (const geom::Vec2& s : true_sources) {
    double best = INFINITY;
    for (const SourceEstimate& e : estimates)
      best = std::min(best, geom::Distance(s, {e.x_m, e.y_m}));
    errors.push_back(best);
  }
  return errors;
}

MapMetrics ComputeMetrics(const Grid& grid, std::span<const double> estimate,
                          std::span<const double> truth, const CoverageMap& coverage,
                          std::span<const geom::Vec2> true_sources,
                          std::span<const SourceEstimate> estimates) {
  MapMetrics m;
  m.rmse = Rmse(grid, estimate, truth);
  m.normalised_rmse = NormalisedRmse(grid, estimate, truth);
  m.coverage_fraction = coverage.Fraction();
  m.source_errors_m = SourceErrors(true_sources, estimates);
  return m;
}

}  // namespace swima::mapping
