// The pace the pond keeps, as the server sees it: simulated seconds over wall seconds across
// the last few wall seconds of clock samples. The web UI shows it beside the requested
// real-time factor (a pond on loaded cores, or a server that falls behind, runs slower).
#pragma once

#include <deque>
#include <optional>

namespace swima::server {

class PaceMeter {
 public:
  // window_s: the wall seconds the pace is measured over (3 s: steady enough to read, and a
  // speed change shows within a few seconds)
  explicit PaceMeter(double window_s = 3.0) : window_s_(window_s) {}

  // A clock sample: the pond's simulated time sim_s, taken at wall time wall_s.
  void Add(double wall_s, double sim_s) {
    if (!points_.empty() && sim_s < points_.back().sim_s) points_.clear();  // another run
    points_.push_back({wall_s, sim_s});
    // keep one point at or before the window's start, so the span covers the whole window
    while (points_.size() > 2 && wall_s - points_[1].wall_s >= window_s_) points_.pop_front();
  }

  // Simulated over wall seconds; none until the samples span a tenth of the window.
  std::optional<double> Factor() const {
    if (points_.size() < 2) return std::nullopt;
    const double wall_span_s = points_.back().wall_s - points_.front().wall_s;
    if (wall_span_s < 0.1 * window_s_) return std::nullopt;
    return (points_.back().sim_s - points_.front().sim_s) / wall_span_s;
  }

 private:
  struct Point {
    double wall_s, sim_s;
  };
  double window_s_;
  std::deque<Point> points_;
};

}  // namespace swima::server
