#include "swima/mapping/lag_compensator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swima::mapping {

LagCompensator::LagCompensator(double lag_s) : lag_s_(lag_s) {
  if (!std::isfinite(lag_s) || lag_s < 0.0) {
    throw std::invalid_argument("mapping::LagCompensator: lag_s must be >= 0 and finite, got " +
                                std::to_string(lag_s));
  }
}

Sample LagCompensator::Push(const Sample& sample) {
  if (!history_.empty() && !(sample.time_s >= history_.back().time_s)) {
    ++out_of_order_;
    return sample;
  }
  history_.push_back({sample.time_s, sample.x_m, sample.y_m});
  const double target_s = sample.time_s - lag_s_;
  // keep one fix at or before the target time
  while (history_.size() >= 2 && history_[1].time_s <= target_s) history_.pop_front();
  Sample out = sample;
  const Fix& a = history_.front();
  if (history_.size() < 2 || target_s <= a.time_s) {
    out.x_m = a.x_m;
    out.y_m = a.y_m;
    return out;
  }
  const Fix& b = history_[1];
  const double u = (target_s - a.time_s) / (b.time_s - a.time_s);
  out.x_m = a.x_m + u * (b.x_m - a.x_m);
  out.y_m = a.y_m + u * (b.y_m - a.y_m);
  return out;
}

void LagCompensator::Reset() {
  history_.clear();
  out_of_order_ = 0;
}

}  // namespace swima::mapping
