// Sensor-lag compensation for one agent's sample stream. A first-order sensor with time
// constant tau reads, on a track where the field changes linearly, the concentration where
// the agent was tau seconds earlier (0.5 s at 22 mm/s is 11 mm behind). The compensator
// keeps the agent's recent positions and moves each reading back to the position at
// time_s - tau, interpolated. One instance per agent; O(1) amortised per sample.
#pragma once

#include <cstdint>
#include <deque>

#include "swima/mapping/sample_bins.h"

namespace swima::mapping {

class LagCompensator {
 public:
  // Throws std::invalid_argument when lag_s is negative or not finite.
  explicit LagCompensator(double lag_s);

  // The sample with its position moved to where the agent was at time_s - lag_s (the
  // earliest position known, for the first lag_s seconds). A sample older than the previous
  // one is returned unchanged and counted.
  Sample Push(const Sample& sample);
  void Reset();

  double lag_s() const { return lag_s_; }
  std::uint64_t out_of_order() const { return out_of_order_; }

 private:
  struct Fix {
    double time_s, x_m, y_m;
  };
  double lag_s_;
  std::deque<Fix> history_;
  std::uint64_t out_of_order_ = 0;
};

}  // namespace swima::mapping
