// Resume and server crashes (docs/resume.md). --resume: steps 1..L of OUT/mission.log are
// re-simulated with the logged commands and publish nothing but samples (the server keeps each
// (agent, seq) once); then live. A server_crash fault is told to the server's owner (`swarm
// run`, which kills the server and maybe restarts it); the pond then waits longer for acks and
// keeps samples on board until the dead server's readers are gone.
#pragma once

#include <atomic>

#include "command_replay.h"
#include "sim_setup.h"
#include "sim_state.h"

namespace swima::sim {

// A server_crash fault (mission fault `fault_index`, due at at_s) has come: told to `notify`
// (none: counted only), and the pond waits longer for acks and holds its samples until the
// dead server's readers are gone. One a resumed log already covers happened in the run that
// wrote it: nothing.
void OnServerCrash(const SimConfig& config, SimState& state, const CommandReplay* replay,
                   const ServerOwnerNotifier& notify, size_t fault_index, double at_s,
                   const mission::ServerCrash& crash);

// Resume: the step's logged commands, as the radio would have delivered them.
void ReplayCommands(const CommandReplay& replay, SimState& state);

// Lockstep: waits for the server's StepAck of state.step, publishing the step again for a
// resumed server that asks for it. False: stopped first. Throws std::runtime_error when the
// server stays silent.
bool AwaitStepAck(const SimConfig& config, SimState& state, PondPorts& ports,
                  const std::atomic<bool>& stop);

}  // namespace swima::sim
