#include "swima/mapping/targets.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace swima::mapping {
namespace {

double ExpectedImprovement(double mean, double variance, double best, double margin) {
  const double gain = mean - best - margin;
  const double sd = std::sqrt(std::max(0.0, variance));
  if (sd <= 0.0) return std::max(0.0, gain);
  const double z = gain / sd;
  const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
  const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
  return gain * cdf + sd * pdf;
}

}  // namespace

std::vector<Target> InformativeTargets(const Grid& grid, const FieldEstimate& estimate,
                                       const TargetParams& params) {
  if (estimate.mean.size() != grid.size() || estimate.variance.size() != grid.size()) {
    throw std::invalid_argument("mapping::InformativeTargets: the estimate has " +
                                std::to_string(estimate.mean.size()) + " / " +
                                std::to_string(estimate.variance.size()) + " values, the grid " +
                                std::to_string(grid.size()) + " cells");
  }
  // scores of the masked cells
  double best = -INFINITY;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (grid.Masked(i)) best = std::max(best, estimate.mean[i]);
  }
  std::vector<std::size_t> cells;
  std::vector<double> score(grid.size(), 0.0);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!grid.Masked(i)) continue;
    score[i] = params.criterion == TargetCriterion::kMaxVariance
                   ? estimate.variance[i]
                   : ExpectedImprovement(estimate.mean[i], estimate.variance[i], best,
                                         params.improvement_margin);
    if (std::isfinite(score[i])) cells.push_back(i);
  }
  std::stable_sort(cells.begin(), cells.end(),
                   [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });

  // greedy selection with a minimum separation
  std::vector<Target> out;
  for (std::size_t i : cells) {
    if (out.size() >= params.count) break;
    const geom::Vec2 c = grid.CellCentre(i);
    bool too_close = false;
    for (const Target& t : out) {
      if (geom::Distance(c, {t.x_m, t.y_m}) < params.min_separation_m) {
        too_close = true;
        break;
      }
    }
    if (!too_close) out.push_back({c.x, c.y, i, score[i]});
  }
  return out;
}

}  // namespace swima::mapping
