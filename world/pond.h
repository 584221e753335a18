// The pond: a Box2D 2.4 world (top view, zero gravity) with polygon walls, polygon obstacles
// and one dynamic body per Swima. Hydrodynamic forces are applied every physics step.
// All inputs and outputs are SI; Box2D units stay inside pond.cpp (see units.h).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "util/rng.h"
#include "geom/polygon.h"
#include "hydrodynamics.h"

namespace swima::world {

// Box2D and the hydrodynamic forces advance every 10 ms; the firmware ticks at its 1 kHz in
// between, against the tails' thrust averaged over the step (impulse-preserving). Derivation:
// the hull's time constants at cruise are 1-2 s (surge: mass / drag slope = 0.9 g / 0.5 mN s/m;
// yaw: inertia / damping slope = 1.4e-7 / 1.1e-7 N m s), so explicit 10 ms steps err by < 1 %,
// and a swimmer at 22 mm/s moves 0.2 mm per step into a contact. The gyro holds the rate of the
// last step (the yaw rate changes by < 1 % in 10 ms).
constexpr double kPhysicsStepS = 0.01;

struct PondDef {
  geom::Polygon boundary;  // walls (metres)
  std::vector<geom::Polygon> obstacles;
  HullParams hull = MakeDefaultHullParams();
  HydroParams hydro = MakeDefaultHydroParams();
  uint64_t seed = 1;
};

// Index of a swimmer body in the pond (value id; 0-based, dense).
struct BodyId {
  uint32_t index = 0;
};

struct BodyState {
  double x_m, y_m, psi_rad;
  double vx_m_s, vy_m_s, yaw_rate_rad_s;
  double surge_m_s;
};

class Pond {
 public:
  explicit Pond(const PondDef& def);
  ~Pond();
  Pond(const Pond&) = delete;
  Pond& operator=(const Pond&) = delete;

  BodyId AddSwimmer(double x_m, double y_m, double psi_rad);
  size_t SwimmerCount() const;

  // Sets the tails' thrust for the coming steps (N, along the body axis).
  void SetThrust(BodyId id, double thrust_tail1_n, double thrust_tail2_n);
  // Freezes a body in place (held by the experimenter's tweezers) or releases it.
  void SetHeld(BodyId id, bool held);

  // Turns a body in place to face `psi_rad` (the experimenter's forceps, paper Sec. III-C).
  void Turn(BodyId id, double psi_rad);

  // Applies drag, thrust and disturbance, then advances Box2D by dt.
  void Step(double dt_s);

  BodyState State(BodyId id) const;
  // Contacts that began with walls / obstacles since the pond was made.
  uint32_t WallContacts(BodyId id) const;
  uint32_t ObstacleContacts(BodyId id) const;

  const PondDef& Def() const { return def_; }

 private:
  struct Impl;
  PondDef def_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swima::world
