// Internal to swima_planner: one Plan or Replan's time limit and progress count, shared by the
// planning threads. The steady clock is read here and nowhere else in the planner: it ends a plan
// with PlanTimeLimitExceeded and calls the progress callback, and never changes a path.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>

#include "swima/planner/survey_planner.h"

namespace swima::planner {

class PlanBudget {
 public:
  PlanBudget(const PlannerConfig& config, std::size_t agents_total, std::size_t lanes_total = 0);

  void SetLanesTotal(std::size_t lanes_total) { lanes_total_ = lanes_total; }

  // Counts lanes done (swept or skipped) and checks the clock: throws PlanTimeLimitExceeded past
  // the limit, calls the progress callback when a period has passed. Thread-safe.
  void Lanes(std::size_t done);
  void AgentDone();

  PlanProgress Progress() const;

 private:
  using Clock = std::chrono::steady_clock;
  void Check();

  const PlannerConfig& config_;
  const Clock::time_point start_;
  const std::size_t agents_total_;
  std::atomic<std::size_t> lanes_total_;
  std::atomic<std::size_t> agents_done_{0};
  std::atomic<std::size_t> lanes_done_{0};
  std::mutex report_mutex_;  // one progress call at a time
  double next_report_s_;     // guarded by report_mutex_
};

}  // namespace swima::planner
