#include "hydrodynamics.h"

#include <cmath>

namespace swima::world {

HullParams MakeDefaultHullParams() {
  return HullParams{};
}
HydroParams MakeDefaultHydroParams() {
  return HydroParams{};
}

double HullDraftM(const HullParams& h, const HydroParams& w) {
  return h.mass_kg / (w.water_density_kg_m3 * h.length_m * h.width_m);
}

BodyWrench HydroDrag(const HullParams& h, const HydroParams& w, const BodyVelocity& v) {
  const double rho = w.water_density_kg_m3;
  const double draft = HullDraftM(h, w);
  const double wetted = h.length_m * h.width_m;
  // laminar skin friction on the wetted bottom (Blasius: Cf = 1.328 / sqrt(Re_L)):
  // F = 0.664 rho A sqrt(nu / L) |u|^1.5
  const double k_skin_surge =
      0.664 * rho * wetted * std::sqrt(w.kinematic_viscosity_m2_s / h.length_m);
  const double k_skin_sway =
      0.664 * rho * wetted * std::sqrt(w.kinematic_viscosity_m2_s / h.width_m);
  // form drag: 0.5 rho Cd A_frontal u|u|
  const double k_form_surge = 0.5 * rho * w.surge_form_cd * h.width_m * draft;
  const double k_form_sway = 0.5 * rho * w.sway_form_cd * h.length_m * draft;
  auto drag = [](double k_skin, double k_form, double u) {
    const double a = std::fabs(u);
    return -(k_skin * std::sqrt(a) * u + k_form * a * u);
  };
  // yaw: strip theory on the sides, N = rho Cd draft L^4 / 64 r|r|
  const double l = h.length_m;
  const double k_yaw_form = rho * w.sway_form_cd * draft * l * l * l * l / 64.0;
  const double r = v.yaw_rad_s;
  const double yaw = -w.yaw_damping_factor * k_yaw_form * std::fabs(r) * r;
  return {drag(k_skin_surge, k_form_surge, v.surge_m_s), drag(k_skin_sway, k_form_sway, v.sway_m_s),
          yaw};
}

BodyWrench TailThrust(const HullParams& h, double thrust_tail1_n, double thrust_tail2_n) {
  // tail 1 at y = -d (right), tail 2 at y = +d (left); torque z = x Fy - y Fx
  return {thrust_tail1_n + thrust_tail2_n, 0.0,
          h.tail_offset_m * (thrust_tail1_n - thrust_tail2_n)};
}

double StepDisturbance(const HydroParams& w, DisturbanceState& s, double dt_s, util::Rng& rng) {
  // exact OU update: stationary standard deviation = disturbance_torque_nm
  const double a = std::exp(-dt_s / w.disturbance_tau_s);
  s.torque_nm = a * s.torque_nm + w.disturbance_torque_nm * std::sqrt(1.0 - a * a) * rng.Normal();
  return s.torque_nm;
}

}  // namespace swima::world
