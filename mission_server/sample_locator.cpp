#include "sample_locator.h"

#include <algorithm>
#include <cmath>

namespace swima::server {

SampleLocator::SampleLocator(size_t agents, double lag_s, double keep_s)
    : agents_(agents), lag_s_(lag_s), keep_s_(keep_s) {}

bool SampleLocator::PoseAt(const std::deque<Pose>& track, double t, double& x, double& y) {
  if (track.empty() || !(t >= track.front().stamp_s) || t > track.back().stamp_s) return false;
  auto it = std::lower_bound(track.begin(), track.end(), t,
                             [](const Pose& p, double v) { return p.stamp_s < v; });
  if (it == track.begin()) {
    x = it->x_m;
    y = it->y_m;
    return true;
  }
  const Pose& b = *it;
  const Pose& a = *(it - 1);
  const double w = b.stamp_s > a.stamp_s ? (t - a.stamp_s) / (b.stamp_s - a.stamp_s) : 0.0;
  x = a.x_m + w * (b.x_m - a.x_m);
  y = a.y_m + w * (b.y_m - a.y_m);
  return true;
}

bool SampleLocator::Locate(const Agent& a, double t, double& x, double& y) {
  // at or before a pruned window's first pose the whole track would interpolate between that
  // pose and a dropped one: not the same bits, so not located (older than the window anyway)
  if (a.pruned && !a.track.empty() && t <= a.track.front().stamp_s) return false;
  // hostile but finite poses (1e308 apart) interpolate to inf or NaN: not a place (found by
  // fuzz_mission_server_inputs)
  return PoseAt(a.track, t, x, y) && std::isfinite(x) && std::isfinite(y);
}

void SampleLocator::AddPose(uint32_t agent_id, double stamp_s, double x_m, double y_m,
                            std::vector<Located>& out) {
  if (agent_id >= agents_.size() || !std::isfinite(stamp_s)) return;
  Agent& a = agents_[agent_id];
  if (!a.track.empty() && !(stamp_s > a.track.back().stamp_s)) return;
  a.track.push_back({stamp_s, x_m, y_m});
  // keep the last pose at or before stamp - keep_s: it brackets a sample measured then
  while (a.track.size() >= 2 && a.track[1].stamp_s <= stamp_s - keep_s_) {
    a.track.pop_front();
    a.pruned = true;
  }
  // the waiting samples this pose reaches
  auto keep = a.waiting.begin();
  for (auto it = a.waiting.begin(); it != a.waiting.end(); ++it) {
    double x = 0, y = 0;
    if (it->t_s > stamp_s) {
      *keep++ = *it;
    } else if (Locate(a, it->t_s, x, y)) {
      out.push_back({agent_id, it->seq, x, y});
    } else {
      ++unlocatable_;
    }
  }
  a.waiting.erase(keep, a.waiting.end());
}

void SampleLocator::AddSample(uint32_t agent_id, uint32_t seq, double time_s,
                              std::vector<Located>& out) {
  if (agent_id >= agents_.size() || !std::isfinite(time_s)) return;
  Agent& a = agents_[agent_id];
  const double t = time_s - lag_s_;
  double x = 0, y = 0;
  if (Locate(a, t, x, y)) {
    out.push_back({agent_id, seq, x, y});
  } else if (a.track.empty() || t > a.track.back().stamp_s) {
    a.waiting.push_back({seq, t});
  } else {
    ++unlocatable_;  // before the window (or before the agent's first pose)
  }
}

size_t SampleLocator::waiting() const {
  size_t n = 0;
  for (const Agent& a : agents_) n += a.waiting.size();
  return n;
}

}  // namespace swima::server
