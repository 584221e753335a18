#include "mission_setup.h"

namespace swima::sim {
AgentDef AgentDefFromMission(const mission::Mission& m) {
  AgentDef def = MakeDefaultAgentDef();
  const auto& o = m.agents.firmware;
  if (o.c_e) def.firmware.c_e = *o.c_e;
  if (o.u_max) def.firmware.u_max = *o.u_max;
  if (o.u_max) def.firmware.u_psi_limit = *o.u_max;
  if (o.c_p) def.firmware.c_p = *o.c_p;
  if (o.c_i) def.firmware.c_i = *o.c_i;
  if (o.c_1) def.firmware.c_1 = *o.c_1;
  if (o.c_2) def.firmware.c_2 = *o.c_2;
  if (o.t_s_s) def.firmware.t_s = *o.t_s_s;
  if (o.f_a_hz) def.firmware.f_a_hz = *o.f_a_hz;
  // swarm missions steer agents by radio: a loss-of-link failsafe holds the last heading for
  // 1 s without a valid command (ten missed control steps), then stops the tails 5 s later
  def.firmware.failsafe_hold_s = 1.0;
  def.firmware.failsafe_stop_s = 5.0;
  if (o.failsafe_hold_s) def.firmware.failsafe_hold_s = *o.failsafe_hold_s;
  if (o.failsafe_stop_s) def.firmware.failsafe_stop_s = *o.failsafe_stop_s;
  def.cell.capacity_mah = m.agents.battery_capacity_mah;
  def.power.ideal_regulator = m.agents.ideal_regulator;
  FinalizeAgentDef(def);
  ValidateAgentDef(def);
  return def;
}

world::PondDef PondDefFromMission(const mission::Mission& m) {
  world::PondDef p;
  p.boundary = m.pond.boundary;
  for (const auto& ob : m.pond.obstacles) p.obstacles.push_back(ob.polygon);
  p.hydro.current_x_m_s = m.pond.current_m_s.x;
  p.hydro.current_y_m_s = m.pond.current_m_s.y;
  p.seed = m.seed;
  return p;
}

world::PollutionField FieldFromMission(const mission::Mission& m) {
  world::PollutionField f;
  f.background = m.pollution.background;
  for (const auto& s : m.pollution.sources)
    f.sources.push_back(
        {s.position_m.x, s.position_m.y, s.strength, s.spread_m, s.start_s, s.stop_s});
  return f;
}

world::TrackerParams TrackerFromMission(const mission::Mission& m) {
  const auto& t = m.pond.tracker;
  return {t.rate_hz, t.position_noise_m, t.heading_noise_rad, t.latency_s};
}

models::ConcentrationSensorParams SensorFromMission(const mission::Mission& m) {
  const auto& s = m.pollution.sensor;
  return {s.sample_rate_hz, s.noise_std, s.response_time_s};
}

}  // namespace swima::sim
