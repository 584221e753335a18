#include "sma_tail.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swima::models {
namespace {
double CrossSection(const SmaParams& p) {
  return std::numbers::pi * 0.25 * p.diameter_m * p.diameter_m;
}
}  // namespace

SmaParams MakeDefaultSmaParams() {
  return SmaParams{};
}

double WireResistanceOhm(const SmaParams& p) {
  return p.resistance_ohm_per_m * p.length_m;
}
double WireHeatCapacityJk(const SmaParams& p) {
  return p.density_kg_m3 * CrossSection(p) * p.length_m * p.specific_heat_j_kgk;
}
double WireLatentHeatJ(const SmaParams& p) {
  return p.density_kg_m3 * CrossSection(p) * p.length_m * p.latent_heat_j_kg;
}
double WireCoolingWk(const SmaParams& p) {
  return p.h_w_m2k * std::numbers::pi * p.diameter_m * p.length_m;
}

SmaState MakeSmaState(const SmaParams& p) {
  SmaState s;
  s.temperature_c = s.peak_temperature_c = p.ambient_c;
  return s;
}

double StepSmaTail(const SmaParams& p, SmaState& s, double current_a, double dt_s) {
  const double c = WireHeatCapacityJk(p);
  if (s.burnt) current_a = 0.0;  // a burnt wire no longer contracts or conducts usefully

  // heat: C dT/dt = I^2 R - G (T - T_amb), exact over dt for constant power
  const double g = WireCoolingWk(p);
  const double power_w = current_a * current_a * WireResistanceOhm(p);
  const double t_inf = p.ambient_c + power_w / g;
  const double a = std::exp(-dt_s * g / c);
  double t = t_inf + (s.temperature_c - t_inf) * a;

  // transform with hysteresis; the latent heat is taken from (or given to) the wire
  const double up = std::clamp((t - p.a_s_c) / (p.a_f_c - p.a_s_c), 0.0, 1.0);
  const double down = std::clamp((t - p.m_f_c) / (p.m_s_c - p.m_f_c), 0.0, 1.0);
  const double xi = std::clamp(s.austenite, up, down);
  t -= WireLatentHeatJ(p) * (xi - s.austenite) / c;
  s.austenite = xi;
  s.temperature_c = t;
  s.peak_temperature_c = std::max(s.peak_temperature_c, t);
  if (t > p.burn_c) s.burnt = true;

  // transmission -> tail: the tail follows the stroke with a first-order lag
  const double target = p.stroke_max_rad * s.austenite;
  const double b = std::exp(-dt_s / p.tail_tau_s);
  const double stroke = target + (s.stroke_rad - target) * b;
  s.stroke_rate_rad_s = (stroke - s.stroke_rad) / dt_s;
  s.stroke_rad = stroke;
  return p.thrust_n_per_rad2_s2 * s.stroke_rate_rad_s * s.stroke_rate_rad_s;
}

}  // namespace swima::models
