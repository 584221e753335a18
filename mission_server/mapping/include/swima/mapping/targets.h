// Informative sampling targets for an adaptive phase of the survey.
#pragma once

#include <cstddef>
#include <vector>

#include "swima/mapping/field_mapper.h"
#include "swima/mapping/grid.h"

namespace swima::mapping {

enum class TargetCriterion {
  kMaxVariance,          // where the map knows least (exploration)
  kExpectedImprovement,  // E[max(0, c(x) - best - margin)]: uncertain cells near the peak
};

struct TargetParams {
  std::size_t count = 8;          // at most this many targets (e.g. one per agent)
  double min_separation_m = 0.3;  // between any two targets
  TargetCriterion criterion = TargetCriterion::kMaxVariance;
  double improvement_margin = 0.0;  // xi of expected improvement
};

struct Target {
  double x_m = 0.0;  // the cell centre
  double y_m = 0.0;
  std::size_t cell = 0;
  double score = 0.0;  // posterior variance, or expected improvement
};

// Greedy: the masked cells by decreasing score, each taken when it is at least
// min_separation_m from every target taken before. Best first. Throws std::invalid_argument
// when the estimate does not match the grid.
std::vector<Target> InformativeTargets(const Grid& grid, const FieldEstimate& estimate,
                                       const TargetParams& params = {});

}  // namespace swima::mapping
