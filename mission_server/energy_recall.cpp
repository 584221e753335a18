// Survey::EnergyLow: the survey's recall on the measured energy (issue #14 item 4).
#include <chrono>
#include <cmath>
#include <numbers>

#include "survey.h"
#include "survey_setup.h"

namespace swima::server {

double Survey::HomeBoundM(size_t i, const SurveyAgentInput& a) const {
  // a way home is rarely longer than twice the straight line and a full turn
  const geom::Pose2& home = home_poses_[i];
  return 2.0 * std::hypot(home.x_m - a.x_m, home.y_m - a.y_m) +
         2.0 * std::numbers::pi * kTurningRadiusM;
}

bool Survey::EnergyLow(size_t i, const SurveyAgentInput& a, double t_s) {
  const EnergyPrediction p = Prediction(i);
  // the mission's reserve: a fraction of what a full cell swims at the measured rates
  const double spare_m = p.range_m - m_.survey.reserve_fraction * p.full_range_m;
  // The margin: the way home is planned only every kHomeCheckS, and the agent may swim that
  // much farther from home in between; and the range itself is uncertain by the discharge
  // estimate's sigma (the prior's 30 % at first, shrinking as the agent swims), taken twice.
  const double margin_m = p.speed_m_s * kHomeCheckS + 2.0 * p.relative_std * p.range_m;
  const geom::Pose2& home = home_poses_[i];
  const double bound_m = HomeBoundM(i, a);
  if (spare_m - margin_m > bound_m) return false;  // far from it
  if (home_length_m_[i] < 0 || t_s >= home_check_s_[i]) {
    home_check_s_[i] = t_s + kHomeCheckS;
    const auto t0 = std::chrono::steady_clock::now();
    // the seed of Recall's first attempt: the way it will take if recalled now
    const auto transit = planner_->transit().Plan({a.x_m, a.y_m, a.psi_rad}, home, kTurningRadiusM,
                                                  m_.seed * 1000003ull + i);
    planning_wall_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const bool ok = transit.status == planner::TransitStatus::kOk && transit.poses.size() >= 2;
    home_length_m_[i] = ok ? transit.length_m : bound_m;  // none found: assume the long way
  }
  return spare_m <= home_length_m_[i] + margin_m;
}

}  // namespace swima::server
