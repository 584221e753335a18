// The mission's faults acting on the pond (docs/mission_file.md): applied when due, in file
// order, and undone when their duration has passed.
#pragma once

#include "mission/mission.h"
#include "sim_state.h"

namespace swima::sim {

// Applies the faults due by state.t (mission file and --fault), in file order.
void ApplyDueFaults(const mission::Mission& m, SimState& state);

// Ends the firmware hangs and tracker dropouts whose time is over.
void ExpireFaults(SimState& state);

}  // namespace swima::sim
