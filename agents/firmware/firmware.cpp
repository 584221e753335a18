#include "firmware.h"

#include <algorithm>
#include <cmath>

#include "geom/angle.h"

namespace swima::firmware {
namespace {

void AcceptCommand(const FirmwareParams& p, FirmwareState& s, const CommandMailbox& c) {
  if (!c.fresh) return;
  const bool finite = std::isfinite(c.heading_rad) && std::fabs(c.heading_rad) < 1e6;
  const bool in_order = !s.have_command || c.seq > s.last_seq;
  if (!finite || !in_order) {
    ++s.counters.commands_rejected;  // keep the last valid command
    return;
  }
  s.have_command = true;
  s.last_seq = c.seq;
  s.ticks_since_command = 0;
  s.psi_d_rad = c.heading_rad;
  s.enabled = c.enable;
  ++s.counters.commands_accepted;
  if (s.mode == FirmwareMode::kFailsafeHold || s.mode == FirmwareMode::kFailsafeStop)
    s.mode = FirmwareMode::kRunning;  // (kBooting stays: boot finishes first)
  (void)p;
}

void UpdateFailsafe(const FirmwareParams& p, FirmwareState& s) {
  if (p.failsafe_hold_s <= 0 || !s.have_command) return;
  ++s.ticks_since_command;
  const double silent_s = s.ticks_since_command * p.t_s;
  if (silent_s > p.failsafe_hold_s + std::max(0.0, p.failsafe_stop_s))
    s.mode = FirmwareMode::kFailsafeStop;
  else if (silent_s > p.failsafe_hold_s)
    s.mode = FirmwareMode::kFailsafeHold;
}

}  // namespace

double ComplementaryFilterStep(double psi_hat_prev, double rate_prev, double rate, double c_e,
                               double t_s) {
  return psi_hat_prev + ((1.0 - c_e) * rate_prev + c_e * rate) * t_s;
}

void ActuatorMapping(const FirmwareParams& p, double u_psi, double out_u[2]) {
  // eq. 4: [u1; u2] = [c1 c1; c2 -c2] [u_max; u_psi], then the limits.
  const double up = std::clamp(u_psi, -p.u_psi_limit, p.u_psi_limit);
  out_u[0] = std::clamp(p.c_1 * (p.u_max + up), 0.0, p.duty_abs_max);
  out_u[1] = std::clamp(p.c_2 * (p.u_max - up), 0.0, p.duty_abs_max);
}

uint32_t PwmPeriodTicks(const FirmwareParams& p) {
  const double n = std::round(1.0 / (p.f_a_hz * p.t_s));
  return n < 2.0 ? 2u : static_cast<uint32_t>(n);
}

void FirmwareTick(const FirmwareParams& p, FirmwareState& s, const HalInput& in, HalOutput& out) {
  out.tail_on[0] = out.tail_on[1] = false;
  ++s.tick;

  // boot: power-up timer, then average the gyro while the robot is held still; a command
  // that lands meanwhile is kept for when control starts
  if (s.mode == FirmwareMode::kBooting) {
    if (s.tick > p.power_up_ticks) AcceptCommand(p, s, in.command);
    if (s.tick <= p.power_up_ticks) return;
    s.bias_sum_counts += in.gyro_z_counts;
    const uint32_t n = s.tick - p.power_up_ticks;
    if (n < p.bias_calibration_ticks) return;
    s.gyro_bias_rad_s =
        static_cast<double>(s.bias_sum_counts) / n * p.gyro_sensitivity_rad_s_per_lsb;
    s.mode = FirmwareMode::kRunning;
    s.pwm_tick = 0;
    return;
  }

  // sense: static mapping counts -> rate, then eq. 1
  s.rate_hat_prev_rad_s = s.rate_hat_rad_s;
  s.rate_hat_rad_s = in.gyro_z_counts * p.gyro_sensitivity_rad_s_per_lsb - s.gyro_bias_rad_s;
  s.psi_hat_rad =
      ComplementaryFilterStep(s.psi_hat_rad, s.rate_hat_prev_rad_s, s.rate_hat_rad_s, p.c_e, p.t_s);

  // link: accept a valid command, run the failsafe clock
  AcceptCommand(p, s, in.command);
  UpdateFailsafe(p, s);

  // control: eq. 2 and eq. 3 (integral clamped so c_i * integral stays within u_psi_limit)
  s.psi_e_rad = geom::WrapAngle(s.psi_d_rad - s.psi_hat_rad);
  const bool active = s.enabled && s.mode != FirmwareMode::kFailsafeStop;
  if (active && p.mode == ControlMode::kClosedLoop) {
    s.error_integral_rad_s += s.psi_e_rad * p.t_s;
    if (p.c_i > 0) {
      const double lim = p.u_psi_limit / p.c_i;
      s.error_integral_rad_s = std::clamp(s.error_integral_rad_s, -lim, lim);
    }
    s.u_psi = p.c_p * s.psi_e_rad + p.c_i * s.error_integral_rad_s;
  }

  // act: latch duties at each PWM period start; tail 1 in the first half, tail 2 in the second
  const uint32_t period = PwmPeriodTicks(p);
  if (s.pwm_tick >= period) s.pwm_tick = 0;
  if (s.pwm_tick == 0) {
    double u[2] = {0, 0};
    if (!active) {
      // tails off
    } else if (p.mode == ControlMode::kOpenLoop) {
      u[0] = u[1] = std::clamp(p.open_loop_duty, 0.0, p.duty_abs_max);
    } else {
      ActuatorMapping(p, s.u_psi, u);
    }
    const uint32_t half = period / 2;
    for (int k = 0; k < 2; ++k) {
      s.u[k] = u[k];
      s.on_ticks[k] = std::min(half, static_cast<uint32_t>(std::lround(u[k] * period)));
    }
  }
  const uint32_t half = period / 2;
  out.tail_on[0] = s.pwm_tick < s.on_ticks[0];
  out.tail_on[1] = s.pwm_tick >= half && s.pwm_tick < half + s.on_ticks[1];
  ++s.pwm_tick;
}

FirmwareTelemetry FirmwareReport(const FirmwareState& s) {
  return {s.psi_hat_rad,
          s.rate_hat_rad_s,
          s.psi_d_rad,
          s.u[0],
          s.u[1],
          s.mode,
          s.counters.commands_rejected};
}

}  // namespace swima::firmware
