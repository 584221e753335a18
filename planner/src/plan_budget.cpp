#include "plan_budget.h"

#include <cstdio>
#include <string>

namespace swima::planner {

namespace {

std::string LimitMessage(double limit_s, const PlanProgress& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "planning exceeded its time limit of %g s (survey.plan_time_limit_s): %zu of %zu "
                "agents and %zu of %zu lanes planned in %.1f s",
                limit_s, p.agents_done, p.agents_total, p.lanes_done, p.lanes_total, p.elapsed_s);
  return buf;
}

}  // namespace

PlanTimeLimitExceeded::PlanTimeLimitExceeded(double limit_s, const PlanProgress& progress)
    : std::runtime_error(LimitMessage(limit_s, progress)), limit_s_(limit_s), progress_(progress) {}

PlanBudget::PlanBudget(const PlannerConfig& config, std::size_t agents_total,
                       std::size_t lanes_total)
    : config_(config),
      start_(Clock::now()),
      agents_total_(agents_total),
      lanes_total_(lanes_total),
      next_report_s_(config.progress_period_s) {}

void PlanBudget::Lanes(std::size_t done) {
  lanes_done_ += done;
  Check();
}

void PlanBudget::AgentDone() {
  ++agents_done_;
  Check();
}

PlanProgress PlanBudget::Progress() const {
  PlanProgress p;
  p.agents_done = agents_done_;
  p.agents_total = agents_total_;
  p.lanes_done = lanes_done_;
  p.lanes_total = lanes_total_;
  p.elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
  return p;
}

void PlanBudget::Check() {
  const PlanProgress p = Progress();
  if (p.elapsed_s > config_.time_limit_s) throw PlanTimeLimitExceeded(config_.time_limit_s, p);
  if (!config_.on_progress) return;
  const std::lock_guard<std::mutex> lock(report_mutex_);
  if (p.elapsed_s < next_report_s_) return;
  next_report_s_ = p.elapsed_s + config_.progress_period_s;
  config_.on_progress(p);
}

}  // namespace swima::planner
