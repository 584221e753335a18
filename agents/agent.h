// One Swima: firmware + gyro + power path + two SMA tails, stepped at the firmware tick.
// AgentDef is constant configuration; AgentState holds everything a run changes.
#pragma once

#include <cstdint>

#include "agents/firmware/firmware.h"
#include "agents/models/battery.h"
#include "agents/models/gyro.h"
#include "agents/models/power_path.h"
#include "util/rng.h"
#include "agents/models/sma_tail.h"
#include "util/agent_health.h"

namespace swima {

struct AgentId {
  uint32_t value = 0;
};

struct AgentDef {
  firmware::FirmwareParams firmware;
  models::GyroParams gyro;
  models::CellParams cell;
  models::PowerPathParams power;
  models::SmaParams sma;  // both wires alike; their paths differ (power.tail_extra_ohm)
};

// The paper's Swima: Table I firmware, 14 mAh cell, the calibrated models.
AgentDef MakeDefaultAgentDef();
// Re-derives the dependent parameters (tail-1 path resistance) after edits to the cell/wire.
void FinalizeAgentDef(AgentDef& def);
// Throws std::invalid_argument naming the first bad parameter.
void ValidateAgentDef(const AgentDef& def);

struct AgentCounters {
  uint32_t brownouts = 0;
  uint32_t full_pulses = 0;       // pulses that ran for their scheduled on-time
  uint32_t truncated_pulses = 0;  // pulses cut short by a reset
};

struct AgentState {
  firmware::FirmwareState fw;
  models::GyroState gyro;
  models::CellState cell;
  models::PowerPathState power;
  models::SmaState sma[2];
  util::Rng rng;
  AgentCounters counters;
  bool off = false;                  // switched off / removed (kill fault, retrieved)
  bool hung = false;                 // firmware hang fault: outputs frozen
  double forced_reset_until_s = -1;  // brown-out fault: supply held below the threshold
  bool tail_on[2] = {false, false};
  uint32_t pulse_ticks[2] = {0, 0};
  double time_s = 0;
};

AgentState MakeAgentState(const AgentDef& def, uint64_t seed, AgentId id);

struct AgentTickInput {
  double yaw_rate_rad_s = 0;  // true body yaw rate from the world
  firmware::CommandMailbox command;
};

struct AgentTickOutput {
  double thrust_n[2] = {0, 0};  // along the body axis, tail 1 (right) and tail 2 (left)
};

// One firmware tick (def.firmware.t_s): sense, control, power, actuate.
void AgentTick(const AgentDef& def, AgentState& s, const AgentTickInput& in, AgentTickOutput& out);

// AgentHealth and AgentHealthName: util/agent_health.h.
AgentHealth AgentHealthOf(const AgentState& s);

}  // namespace swima
