#include "energy_estimator.h"

#include <algorithm>
#include <cmath>

#include "geom/angle.h"

namespace swima::server {
namespace {

// Closed-loop figures of the default Swima (Table I firmware, 14 mAh, LDO) that the prior
// scales: the first brown-out after 515 s of survey swimming, at about half the charge (the
// paper's "~50 % of the energy unused", Sec. III-C; 0.506-0.508 in the coupled model, tests/
// mission_server/energy_estimator_test.cpp), at 28 mm/s over ground.
constexpr double kNominalCapacityMah = 14.0;
constexpr double kNominalEnduranceS = 515.0;
constexpr double kLdoBrownoutSoc = 0.5;
constexpr double kNominalSpeedMS = 0.028;
// Table I: u_max 0.07, c_1 + c_2 = 3. The wires' on-time per second, and so the charge, scales
// with u_max (c_1 + c_2); the PWM frequency does not change it (the duty is a fraction).
constexpr double kNominalDutySum = 0.07 * 3.0;
// An ideal regulator draws the cell down to its 3.0 V cut-off under a pulse: OCV 3.40 V at SOC
// 0.05 less a pulse's 0.26-0.28 V sag (measured in the coupled model) is just above it.
constexpr double kIdealCutoffSoc = 0.05;
// The prior is worth 5 s of measured swimming (10 PWM periods at 2 Hz): the cell's own
// coulomb counter over that span beats a label capacity that may be off by 30 % (the
// suite's wrong-prior case; small cells vary and age), whose sigma this is.
constexpr double kPriorWeightS = 5.0;
constexpr double kPriorRelativeStd = 0.3;
// A step between two samples longer than this is a gap (a lost link, a paused run), not
// evidence: 1 s is ten telemetry periods.
constexpr double kMaxGapS = 1.0;
// Speed and turn rate are taken over windows of 2 s of swimming: about 60 mm and at most 30 deg
// (turns of 11-15 deg/s, so the chord is within 1 % of the arc) against the tracker's noise of
// a few mm and a degree or two per pose. Summed over 0.1 s steps of ~3 mm the noise itself
// was measured: 45 mm/s over ground for a Swima swimming 28-34.
constexpr double kPoseWindowS = 2.0;

}  // namespace

EnergyPrior EnergyPriorOf(const mission::Mission& m) {
  const auto& fw = m.agents.firmware;
  const double duty_sum = fw.u_max.value_or(0.07) * (fw.c_1.value_or(2.0) + fw.c_2.value_or(1.0));
  EnergyPrior p;
  p.brownout_soc = m.agents.ideal_regulator ? kIdealCutoffSoc : kLdoBrownoutSoc;
  p.discharge_soc_per_s = (1.0 - kLdoBrownoutSoc) / kNominalEnduranceS *
                          (kNominalCapacityMah / m.agents.battery_capacity_mah) *
                          std::max(0.1, duty_sum / kNominalDutySum);
  p.speed_m_s = kNominalSpeedMS;
  p.weight_s = kPriorWeightS;
  p.relative_std = kPriorRelativeStd;
  return p;
}

void EnergyObservePose(EnergyEstimate& e, double t_s, double x_m, double y_m, double psi_rad,
                       bool swimming) {
  const double dt_s = t_s - e.pose_t_s;
  const bool continued = e.have_pose && swimming && dt_s > 0 && dt_s <= kMaxGapS;
  e.have_pose = true;
  e.pose_t_s = t_s;
  if (!continued) {  // a new window starts here
    e.anchor_t_s = t_s;
    e.anchor_x_m = x_m;
    e.anchor_y_m = y_m;
    e.anchor_psi_rad = psi_rad;
    return;
  }
  const double window_s = t_s - e.anchor_t_s;
  if (window_s < kPoseWindowS) return;
  e.swim_s += window_s;
  e.distance_m += std::hypot(x_m - e.anchor_x_m, y_m - e.anchor_y_m);
  e.turned_rad += std::fabs(geom::WrapAngle(psi_rad - e.anchor_psi_rad));
  e.anchor_t_s = t_s;
  e.anchor_x_m = x_m;
  e.anchor_y_m = y_m;
  e.anchor_psi_rad = psi_rad;
}

void EnergyObserveTelemetry(EnergyEstimate& e, double t_s, double soc, AgentHealth health,
                            unsigned brownouts, bool swimming) {
  if ((health == AgentHealth::kBrownedOut || brownouts > 0) && !e.browned_out) {
    e.browned_out = true;
    e.brownout_soc = soc;
  }
  const double dt_s = t_s - e.soc_t_s;
  if (e.have_soc && swimming && health == AgentHealth::kRunning && dt_s > 0 && dt_s <= kMaxGapS) {
    e.soc_swim_s += dt_s;
    e.soc_used += std::max(0.0, e.soc - soc);  // a charge that rose is a reading, not a use
  }
  e.have_soc = true;
  e.soc_t_s = t_s;
  e.soc = soc;
}

EnergyPrediction EnergyPredict(const EnergyPrior& prior, const EnergyEstimate& e) {
  EnergyPrediction p;
  const double w = prior.weight_s;
  p.speed_m_s = (w * prior.speed_m_s + e.distance_m) / (w + e.swim_s);
  p.turn_rate_rad_s = e.swim_s > 0 ? e.turned_rad / e.swim_s : 0.0;
  p.discharge_soc_per_s = (w * prior.discharge_soc_per_s + e.soc_used) / (w + e.soc_swim_s);
  p.discharge_soc_per_m = p.discharge_soc_per_s / std::max(1e-6, p.speed_m_s);
  p.relative_std = prior.relative_std * std::sqrt(w / (w + e.soc_swim_s));
  p.brownout_soc = prior.brownout_soc;
  const double rate = std::max(1e-9, p.discharge_soc_per_s);
  p.time_to_brownout_s = std::max(0.0, e.soc - p.brownout_soc) / rate;
  p.range_m = p.time_to_brownout_s * p.speed_m_s;
  p.full_range_m = std::max(0.0, 1.0 - p.brownout_soc) / rate * p.speed_m_s;
  return p;
}

}  // namespace swima::server
