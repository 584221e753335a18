#include "firmware_params.h"

#include <cmath>

namespace swima::firmware {

FirmwareParams MakeDefaultFirmwareParams() {
  return FirmwareParams{};
}

const char* ValidateFirmwareParams(const FirmwareParams& p) {
  auto bad = [](double v, double lo, double hi) { return !std::isfinite(v) || v < lo || v > hi; };
  if (bad(p.c_e, 0.0, 1.0)) return "c_e must be in [0, 1]";
  if (bad(p.u_max, 0.0, 0.5)) return "u_max must be in [0, 0.5]";
  if (bad(p.c_p, 0.0, 1e3)) return "c_p must be in [0, 1000] rad^-1";
  if (bad(p.c_i, 0.0, 1e3)) return "c_i must be in [0, 1000] rad^-1 s^-1";
  if (bad(p.c_1, 0.0, 10.0)) return "c_1 must be in [0, 10]";
  if (bad(p.c_2, 0.0, 10.0)) return "c_2 must be in [0, 10]";
  if (bad(p.t_s, 1e-5, 0.1)) return "t_s must be in [1e-5, 0.1] s";
  if (bad(p.f_a_hz, 0.01, 0.5 / p.t_s)) return "f_a_hz must be in [0.01, 1/(2 t_s)] Hz";
  if (bad(p.u_psi_limit, 0.0, 0.5)) return "u_psi_limit must be in [0, 0.5]";
  if (bad(p.duty_abs_max, 0.0, 0.5)) return "duty_abs_max must be in [0, 0.5]";
  if (bad(p.open_loop_duty, 0.0, 0.5)) return "open_loop_duty must be in [0, 0.5]";
  if (bad(p.gyro_sensitivity_rad_s_per_lsb, 1e-9, 1.0)) return "gyro sensitivity out of range";
  if (bad(p.failsafe_hold_s, -1.0, 1e6) || bad(p.failsafe_stop_s, -1.0, 1e6))
    return "failsafe times out of range";
  return nullptr;
}

}  // namespace swima::firmware
