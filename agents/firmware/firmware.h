// The Swima's embedded heading controller (paper Sec. III-A, Fig. 3, eq. 1-4, Table I),
// written as firmware: a pure step over a state struct and a params struct, no heap, no
// exceptions, no I/O; hardware only through HalInput / HalOutput.
#pragma once

#include <cstdint>

#include "firmware_params.h"
#include "hal.h"

namespace swima::firmware {

enum class FirmwareMode : uint8_t {
  kBooting = 0,       // power-up timer, then gyro zero-rate calibration
  kRunning = 1,       // control law active
  kFailsafeHold = 2,  // link lost: hold the last heading
  kFailsafeStop = 3,  // link lost for long: tails off
};

struct FirmwareCounters {
  uint32_t commands_accepted = 0;
  uint32_t commands_rejected = 0;  // non-finite heading, stale or repeated sequence number
  uint32_t nonfinite_gyro = 0;     // never expected from an int16 register; kept for symmetry
};

// Everything the MCU holds in RAM. A reset (brown-out) is `state = FirmwareState{}`.
struct FirmwareState {
  FirmwareMode mode = FirmwareMode::kBooting;
  uint32_t tick = 0;  // ticks since reset

  // sense
  int64_t bias_sum_counts = 0;
  double gyro_bias_rad_s = 0;
  double rate_hat_rad_s = 0;       // \hat{\dot\psi}[i]
  double rate_hat_prev_rad_s = 0;  // \hat{\dot\psi}[i-1]
  double psi_hat_rad = 0;          // eq. 1

  // control
  double psi_d_rad = 0;
  bool enabled = true;
  double psi_e_rad = 0;             // eq. 2 (wrapped)
  double error_integral_rad_s = 0;  // sum psi_e T_s (eq. 3), clamped against wind-up
  double u_psi = 0;                 // eq. 3
  double u[2] = {0, 0};             // eq. 4 after limits, as latched for the current period

  // command link
  bool have_command = false;
  uint32_t last_seq = 0;
  uint32_t ticks_since_command = 0;

  // PWM
  uint32_t pwm_tick = 0;  // position within the PWM period
  uint32_t on_ticks[2] = {0, 0};

  FirmwareCounters counters;
};

// What the firmware reports (telemetry, the agent, the host): the only view of its RAM
// outside the firmware and the agent tick.
struct FirmwareTelemetry {
  double psi_hat_rad;
  double rate_hat_rad_s;
  double psi_d_rad;
  double u1;
  double u2;
  FirmwareMode mode;
  uint32_t commands_rejected;
};

// One T_s tick: sense -> estimate -> control -> PWM. Pure: same inputs, same outputs.
void FirmwareTick(const FirmwareParams& p, FirmwareState& s, const HalInput& in, HalOutput& out);

// What a brown-out or power cycle does to RAM.
inline void FirmwareReset(FirmwareState& s) {
  s = FirmwareState{};
}

FirmwareTelemetry FirmwareReport(const FirmwareState& s);

// Pieces of the step, exposed for unit tests against hand-computed values.
double ComplementaryFilterStep(double psi_hat_prev_rad, double rate_prev_rad_s, double rate_rad_s,
                               double c_e, double t_s);                        // eq. 1
void ActuatorMapping(const FirmwareParams& p, double u_psi, double out_u[2]);  // eq. 4 + limits
uint32_t PwmPeriodTicks(const FirmwareParams& p);

}  // namespace swima::firmware
