#include "tracker.h"

namespace swima::world {

Tracker::Tracker(const TrackerParams& p, size_t agents, uint64_t seed)
    : p_(p), lines_(agents), dropped_(agents, 0), rng_(util::StreamSeed(seed, 0, 3)) {}

void Tracker::Measure(size_t i, double t_s, double x_m, double y_m, double psi_rad) {
  // draw the noise whether or not the agent is seen, so a dropout does not shift the others
  const double nx = p_.position_noise_m * rng_.Normal();
  const double ny = p_.position_noise_m * rng_.Normal();
  const double npsi = p_.heading_noise_rad * rng_.Normal();
  if (dropped_[i]) return;
  lines_[i].push_back({t_s, x_m + nx, y_m + ny, psi_rad + npsi});
}

std::vector<TrackedPose> Tracker::Deliver(size_t i, double t_s) {
  std::vector<TrackedPose> out;
  auto& line = lines_[i];
  while (!line.empty() && line.front().stamp_s + p_.latency_s <= t_s + 1e-9) {
    out.push_back(line.front());
    line.pop_front();
  }
  return out;
}

void Tracker::SetDropout(size_t i, bool dropped) {
  dropped_[i] = dropped ? 1 : 0;
}

}  // namespace swima::world
