#include "agent.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swima {

AgentDef MakeDefaultAgentDef() {
  AgentDef def;
  def.firmware = firmware::MakeDefaultFirmwareParams();
  def.gyro = models::MakeDefaultGyroParams();
  def.cell = models::MakeDefaultCellParams();
  def.sma = models::MakeDefaultSmaParams();
  FinalizeAgentDef(def);
  return def;
}

void FinalizeAgentDef(AgentDef& def) {
  models::DeriveTailPaths(def.power, models::WireResistanceOhm(def.sma), def.cell);
}

void ValidateAgentDef(const AgentDef& def) {
  if (const char* why = firmware::ValidateFirmwareParams(def.firmware))
    throw std::invalid_argument(std::string("firmware parameter: ") + why);
  if (!(def.cell.capacity_mah > 0) || !std::isfinite(def.cell.capacity_mah))
    throw std::invalid_argument("battery capacity must be a positive number of mAh, got " +
                                std::to_string(def.cell.capacity_mah));
  if (!(def.cell.r0_ohm >= 0) || !(def.sma.length_m > 0))
    throw std::invalid_argument("cell resistance and wire length must be positive");
}

AgentState MakeAgentState(const AgentDef& def, uint64_t seed, AgentId id) {
  AgentState s;
  s.rng.Seed(util::StreamSeed(seed, id.value, 1));
  s.gyro = models::MakeGyroState(def.gyro, s.rng);
  for (auto& w : s.sma) w = models::MakeSmaState(def.sma);
  s.power.mcu_powered = true;
  return s;
}

void AgentTick(const AgentDef& def, AgentState& s, const AgentTickInput& in, AgentTickOutput& out) {
  const double dt = def.firmware.t_s;
  s.time_s += dt;

  // sense: the gyro samples whether or not the MCU is alive
  firmware::HalInput hal_in;
  hal_in.gyro_z_counts = models::GyroSample(def.gyro, s.gyro, in.yaw_rate_rad_s, dt, s.rng);
  hal_in.command = in.command;

  // control: the firmware runs only while the MCU has power
  firmware::HalOutput hal_out;
  if (s.power.mcu_powered && !s.off) {
    if (s.hung) {
      hal_out.tail_on[0] = s.tail_on[0];
      hal_out.tail_on[1] = s.tail_on[1];
    } else {
      firmware::FirmwareTick(def.firmware, s.fw, hal_in, hal_out);
    }
  }

  // power: the cell feeds the electronics and the gated wires; a sag resets the MCU
  const bool forced = s.time_s < s.forced_reset_until_s;
  bool gate[2] = {hal_out.tail_on[0] && !s.off && !forced, hal_out.tail_on[1] && !s.off && !forced};
  models::PowerStep ps = models::StepPowerPath(
      def.power, def.cell, models::WireResistanceOhm(def.sma), s.power, s.cell, gate, dt);
  if (forced && s.power.mcu_powered) {  // the fault holds the supply down
    if (!ps.released_now) {
      ++s.power.brownouts;
      ps.reset_now = true;
    }
    s.power.mcu_powered = false;
    ps.wire_current_a[0] = ps.wire_current_a[1] = 0;
  }
  if (ps.reset_now) {
    ++s.counters.brownouts;
    firmware::FirmwareReset(s.fw);  // RAM is gone
    s.hung = false;
    for (int k = 0; k < 2; ++k) {
      if (s.pulse_ticks[k] > 0) ++s.counters.truncated_pulses;
      s.pulse_ticks[k] = 0;
    }
  }

  // act: wires heat, tails stroke
  for (int k = 0; k < 2; ++k) {
    const bool on = ps.wire_current_a[k] > 0;
    if (on) {
      ++s.pulse_ticks[k];
    } else if (s.tail_on[k] && s.pulse_ticks[k] > 0) {
      if (s.pulse_ticks[k] >= s.fw.on_ticks[k] && s.fw.on_ticks[k] > 0) ++s.counters.full_pulses;
      s.pulse_ticks[k] = 0;
    }
    s.tail_on[k] = on;
    out.thrust_n[k] = models::StepSmaTail(def.sma, s.sma[k], ps.wire_current_a[k], dt);
  }
}

AgentHealth AgentHealthOf(const AgentState& s) {
  if (s.off) return AgentHealth::kOff;
  if (!s.power.mcu_powered) return AgentHealth::kBrownedOut;
  switch (s.fw.mode) {
    case firmware::FirmwareMode::kBooting:
      return AgentHealth::kBooting;
    case firmware::FirmwareMode::kFailsafeHold:
    case firmware::FirmwareMode::kFailsafeStop:
      return AgentHealth::kFailsafe;
    default:
      return AgentHealth::kRunning;
  }
}

}  // namespace swima
