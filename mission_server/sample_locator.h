// Where each agent was when it took a sample: the tracker pose at time_s - the sensor's
// response time, linearly interpolated between the two poses around it. Keeps only a window
// of each agent's recent poses (not the whole mission's track) and the samples that are still
// waiting for a pose after their measurement time; a sample is located as soon as one
// arrives, with the same two poses, so the same position, as over the whole track.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

namespace swima::server {

class SampleLocator {
 public:
  struct Located {
    uint32_t agent_id, seq;
    double x_m, y_m;
  };

  // `keep_s`: how far behind its newest pose an agent's window reaches; a sample measured
  // before that (delayed by more than about keep_s) cannot be located.
  SampleLocator(size_t agents, double lag_s, double keep_s);

  // A pose of agent `agent_id` at `stamp_s` (one not newer than the agent's newest is ignored:
  // the tracker stamps each step once); appends the waiting samples it locates to `out`. The
  // caller bounds stamps by its clock (a hostile stamp of 1e300 would otherwise end the track).
  void AddPose(uint32_t agent_id, double stamp_s, double x_m, double y_m,
               std::vector<Located>& out);
  // A new sample: appended to `out` if its pose is known, else it waits for one (or, measured
  // before the window, is counted in unlocatable()).
  void AddSample(uint32_t agent_id, uint32_t seq, double time_s, std::vector<Located>& out);

  size_t waiting() const;
  uint64_t unlocatable() const { return unlocatable_; }

  struct Pose {
    double stamp_s, x_m, y_m;
  };
  // The position at t on a track with increasing stamps, interpolated between the poses
  // around t; false outside the track.
  static bool PoseAt(const std::deque<Pose>& track, double t, double& x, double& y);

  // The server's checkpoint (server_checkpoint.cpp): every field a step changes, both ways.
  template <class Ar>
  void Io(Ar& ar);

 private:
  struct Waiting {
    uint32_t seq;
    double t_s;  // measurement time: time_s - lag
  };
  struct Agent {
    std::deque<Pose> track;  // stamps increasing
    bool pruned = false;     // poses before track.front() were dropped
    std::vector<Waiting> waiting;
  };
  static bool Locate(const Agent& a, double t, double& x, double& y);

  std::vector<Agent> agents_;
  double lag_s_, keep_s_;
  uint64_t unlocatable_ = 0;
};

}  // namespace swima::server
