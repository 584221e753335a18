// Swima heading-controller parameters: the paper's Table I as defaults.
#pragma once

#include <cstdint>
#include <numbers>

namespace swima::firmware {

enum class ControlMode : uint8_t {
  kClosedLoop = 0,  // Sec. III-A: eq. 1-4, PI heading control
  kOpenLoop = 1,    // Sec. III-C: fixed alternating duty cycles
};

struct FirmwareParams {
  // Table I of the paper.
  double c_e = 0.5;                   // complementary-filter weight (eq. 1), Table I
  double u_max = 0.07;                // nominal duty cycle, Table I
  double c_p = 0.07 / 0.2618;         // proportional gain, rad^-1, Table I (u_max / 15 deg)
  double c_i = 0.05 * 0.07 / 0.2618;  // integral gain, rad^-1 s^-1, Table I (0.05 c_p)
  double c_1 = 2.0;                   // actuator-mapping gain, tail 1, Table I
  double c_2 = 1.0;                   // actuator-mapping gain, tail 2, Table I
  double t_s = 0.001;                 // controller sampling time, s, Table I
  double f_a_hz = 2.0;                // PWM (actuation) frequency, Table I

  // Limits (our choice; the paper gives only u_max). u_psi is clamped to +-u_max, so each
  // tail's duty stays in [0, 2 c_k u_max]: a tail never gets more than twice its
  // straight-swimming energy per period, and the integral cannot wind up past saturation.
  double u_psi_limit = 0.07;   // |u_psi| limit; equals u_max by default
  double duty_abs_max = 0.45;  // hard cap per tail: < 0.5 keeps the two pulses apart

  // Gyro mapping: LSM6DSOX at +-250 dps full scale, 8.75 mdps/LSB (datasheet Table 3).
  double gyro_sensitivity_rad_s_per_lsb = 8.75e-3 * std::numbers::pi / 180.0;

  // Boot: the PIC's power-up timer (64 ms, PIC16F18326 datasheet PWRT) and a gyro zero-rate
  // calibration while the robot is held still. The paper does not describe one, but without
  // it the LSM6DSOX zero-rate level (+-1 dps typ.) would drift the heading 60 deg/min,
  // which the paper's straight paths rule out.
  uint32_t power_up_ticks = 64;
  uint32_t bias_calibration_ticks = 500;

  // Open loop (Sec. III-C: 1 Hz, 5 % duty, alternating).
  ControlMode mode = ControlMode::kClosedLoop;
  double open_loop_duty = 0.05;

  // Link failsafe (our addition for swarm missions): with no valid heading command for
  // failsafe_hold_s, hold the last heading; after failsafe_stop_s more, stop the tails
  // (failsafe_stop_s <= 0: stop right after the hold time). failsafe_hold_s <= 0 disables the
  // failsafe (the paper's experiments run with a preprogrammed reference).
  double failsafe_hold_s = 0.0;
  double failsafe_stop_s = 0.0;
};

FirmwareParams MakeDefaultFirmwareParams();

// Checks that every parameter is finite and in range; returns nullptr if valid, otherwise a
// static string naming the first bad parameter. Used by setup code (which throws).
const char* ValidateFirmwareParams(const FirmwareParams& p);

}  // namespace swima::firmware
