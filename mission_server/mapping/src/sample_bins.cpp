#include "swima/mapping/sample_bins.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace swima::mapping {

double CellStats::Variance() const {
  if (count < 2) return 0.0;
  const double mean = sum / count;
  return std::max(0.0, sum_sq / count - mean * mean);
}

geom::Vec2 CellStats::Centroid() const {
  if (count == 0) return {};
  return {sum_x_m / count, sum_y_m / count};
}

SampleBins::SampleBins(Grid grid) : grid_(std::move(grid)), cells_(grid_.size()) {}

bool SampleBins::Add(const Sample& sample) {
  if (!std::isfinite(sample.x_m) || !std::isfinite(sample.y_m) || !std::isfinite(sample.value)) {
    ++rejected_non_finite_;
    return false;
  }
  const std::optional<std::size_t> index = grid_.CellAt({sample.x_m, sample.y_m});
  if (!index) {
    ++rejected_outside_;
    return false;
  }
  CellStats& c = cells_[*index];
  if (c.count == 0) visited_.push_back(*index);
  ++c.count;
  c.sum += sample.value;
  c.sum_sq += sample.value * sample.value;
  c.sum_x_m += sample.x_m;
  c.sum_y_m += sample.y_m;
  ++accepted_;
  return true;
}

void SampleBins::Clear() {
  std::fill(cells_.begin(), cells_.end(), CellStats{});
  visited_.clear();
  accepted_ = rejected_outside_ = rejected_non_finite_ = 0;
}

}  // namespace swima::mapping
