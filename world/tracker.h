// The overhead tracker: the pond's camera that measures every agent's pose with noise and a
// latency (the robot itself has no position sensor; in the paper a camera measured paths).
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "util/rng.h"

namespace swima::world {

struct TrackerParams {
  double rate_hz = 20.0;
  double position_noise_m = 0.002;
  double heading_noise_rad = 0.0175;
  double latency_s = 0.05;
};

struct TrackedPose {
  double stamp_s;  // when the pose was measured
  double x_m, y_m, psi_rad;
};

// Per agent: the poses measured but not yet delivered (the latency line).
class Tracker {
 public:
  Tracker(const TrackerParams& p, size_t agents, uint64_t seed);

  // Measures agent i's true pose at time t (call at the tracker rate).
  void Measure(size_t i, double t_s, double x_m, double y_m, double psi_rad);
  // Poses whose latency has elapsed by t, oldest first; removed from the line.
  std::vector<TrackedPose> Deliver(size_t i, double t_s);
  // Drops agent i's measurements while `dropped` (fault injection).
  void SetDropout(size_t i, bool dropped);

  const TrackerParams& params() const { return p_; }

 private:
  TrackerParams p_;
  std::vector<std::deque<TrackedPose>> lines_;
  std::vector<uint8_t> dropped_;
  util::Rng rng_;
};

}  // namespace swima::world
