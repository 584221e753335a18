// The mission's faults acting on the pond (docs/mission_file.md): applied when due, in file
// order, and undone when their duration has passed.
#pragma once

#include <cstddef>
#include <functional>

#include "mission/mission.h"
#include "sim_state.h"

namespace swima::sim {

// A server_crash fault falling due: its index in the mission, when, and its arguments (the
// server is not the pond's; SimHost hands it to sim_resume.h's OnServerCrash).
using ServerCrashEdge =
    std::function<void(size_t fault_index, double at_s, const mission::ServerCrash& crash)>;

// Applies the faults due by state.t (mission file and --fault), in file order.
void ApplyDueFaults(const mission::Mission& m, SimState& state, const ServerCrashEdge& crash);

// Ends the firmware hangs and tracker dropouts whose time is over.
void ExpireFaults(SimState& state);

}  // namespace swima::sim
