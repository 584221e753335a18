// Source estimation: the plumes' centres as local maxima of the posterior mean.
#pragma once

#include <cstddef>
#include <vector>

#include "swima/mapping/field_mapper.h"
#include "swima/mapping/grid.h"

namespace swima::mapping {

struct SourceParams {
  // a masked cell is a candidate when it is a maximum of its 8 neighbours and its mean is at
  // least background + threshold_fraction * (peak - background), peak = the largest mean
  double threshold_fraction = 0.3;
  double min_strength = 0.05;         // and at least this far above the background (5 noise stds)
  double suppression_radius_m = 0.2;  // non-maximum suppression between estimates
  std::size_t max_sources = 8;
};

struct SourceEstimate {
  double x_m = 0.0;  // refined by a quadratic fit over the 3 x 3 cells around the maximum
  double y_m = 0.0;
  double peak_value = 0.0;  // the fitted mean at (x_m, y_m)
  double strength = 0.0;    // peak_value - background
  // rough plume spread from the fit's curvature, sqrt(strength / -curvature); 0 when the fit
  // was not used
  double spread_m = 0.0;
  std::size_t cell = 0;  // the maximum's cell
};

// Estimates, strongest first; empty when nothing stands above the thresholds.
std::vector<SourceEstimate> EstimateSources(const Grid& grid, const FieldEstimate& estimate,
                                            const SourceParams& params = {});

}  // namespace swima::mapping
