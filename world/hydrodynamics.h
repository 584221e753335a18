// Forces the water puts on a Swima hull at the surface: surge, sway and yaw drag (viscous
// and form terms), the tails' thrust at their lateral offsets, and a random disturbance
// (surface flow, meniscus, stroke-to-stroke scatter) that keeps heading hold imperfect.
#pragma once

#include "util/rng.h"

namespace swima::world {

struct HullParams {
  double mass_kg = 0.9e-3;       // paper: 900 mg
  double length_m = 0.040;       // paper: 40 mm body length (22.4 mm/s = 0.56 Bl/s)
  double width_m = 0.016;        // hull beam (assumed from paper Fig. 1/2 proportions)
  double tail_offset_m = 0.004;  // lateral offset of each tail's thrust line (assumed)
};

struct HydroParams {
  double water_density_kg_m3 = 998.0;        // water at 20 C
  double kinematic_viscosity_m2_s = 1.0e-6;  // water at 20 C
  double surge_form_cd = 1.0;                // blunt hull bow (form-drag coefficient, assumed)
  double sway_form_cd = 1.2;                 // flat side (plate-normal coefficient, Hoerner class)
  // Yaw damping: strip-theory form drag of the rotating hull sides, times a factor for the
  // tails, meniscus and flow that strip theory leaves out.
  // Calibrated against experiments turn-left / turn-right.
  double yaw_damping_factor = 20.0;
  // Disturbance: Ornstein-Uhlenbeck yaw torque. Calibrated against experiment heading-hold.
  double disturbance_torque_nm = 3.5e-8;
  double disturbance_tau_s = 1.0;
  double current_x_m_s = 0.0;  // uniform water current (mission file)
  double current_y_m_s = 0.0;
};

HullParams MakeDefaultHullParams();
HydroParams MakeDefaultHydroParams();

// Draft from buoyancy: the hull floats with its weight displaced over its footprint.
double HullDraftM(const HullParams& h, const HydroParams& w);

struct BodyVelocity {
  double surge_m_s;  // along the body axis
  double sway_m_s;   // to the left
  double yaw_rad_s;  // counter-clockwise
};

struct BodyWrench {
  double surge_n;
  double sway_n;
  double yaw_nm;
};

// Drag on a hull moving at `v` relative to the water.
BodyWrench HydroDrag(const HullParams& h, const HydroParams& w, const BodyVelocity& v);

// Thrust of tail 1 (right side) and tail 2 (left side), both along the body axis.
BodyWrench TailThrust(const HullParams& h, double thrust_tail1_n, double thrust_tail2_n);

struct DisturbanceState {
  double torque_nm = 0;
};

double StepDisturbance(const HydroParams& w, DisturbanceState& s, double dt_s, util::Rng& rng);

}  // namespace swima::world
