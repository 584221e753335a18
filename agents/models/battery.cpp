#include "battery.h"

#include <algorithm>
#include <cmath>

namespace swima::models {
namespace {
constexpr std::array<double, 12> kSocKnots = {0.0, 0.05, 0.1, 0.2, 0.3, 0.4,
                                              0.5, 0.6,  0.7, 0.8, 0.9, 1.0};
}

CellParams MakeDefaultCellParams() {
  return CellParams{};
}

double CellOcv(const CellParams& p, double soc) {
  soc = std::clamp(soc, 0.0, 1.0);
  for (size_t i = 1; i < kSocKnots.size(); ++i) {
    if (soc <= kSocKnots[i]) {
      const double t = (soc - kSocKnots[i - 1]) / (kSocKnots[i] - kSocKnots[i - 1]);
      return p.ocv_v[i - 1] + t * (p.ocv_v[i] - p.ocv_v[i - 1]);
    }
  }
  return p.ocv_v.back();
}

double CellEnergyJ(const CellParams& p, double soc_low, double soc_high) {
  const int n = 2000;
  const double q_c = p.capacity_mah * 3.6;
  double e = 0;
  for (int i = 0; i < n; ++i) {
    const double soc = soc_low + (soc_high - soc_low) * (i + 0.5) / n;
    e += CellOcv(p, soc);
  }
  return e * (soc_high - soc_low) / n * q_c;
}

double CellTerminalVoltage(const CellParams& p, const CellState& s, double base_current_a,
                           double load_siemens) {
  // V = OCV - V_rc - R0 (I_base + V G)  =>  V = (OCV - V_rc - R0 I_base) / (1 + R0 G)
  const double e = CellOcv(p, s.soc) - s.v_rc_v - p.r0_ohm * base_current_a;
  return e / (1.0 + p.r0_ohm * load_siemens);
}

void StepCell(const CellParams& p, CellState& s, double current_a, double terminal_v, double dt_s) {
  const double q_c = p.capacity_mah * 3.6;
  s.soc = std::max(0.0, s.soc - current_a * dt_s / q_c);
  s.charge_used_c += current_a * dt_s;
  s.energy_out_j += current_a * terminal_v * dt_s;
  // exact discretisation of dv/dt = (I R1 - v) / tau
  const double a = std::exp(-dt_s / p.tau1_s);
  s.v_rc_v = a * s.v_rc_v + (1.0 - a) * current_a * p.r1_ohm;
}

}  // namespace swima::models
