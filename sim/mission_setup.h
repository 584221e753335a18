// From a mission file to the simulator's own definitions (agents, pond, field, tracker).
#pragma once

#include <vector>

#include "agents/agent.h"
#include "agents/models/concentration_sensor.h"
#include "mission/mission.h"
#include "world/pollution.h"
#include "world/pond.h"
#include "world/tracker.h"

namespace swima::sim {

AgentDef AgentDefFromMission(const mission::Mission& m);
world::PondDef PondDefFromMission(const mission::Mission& m);
world::PollutionField FieldFromMission(const mission::Mission& m);
world::TrackerParams TrackerFromMission(const mission::Mission& m);
models::ConcentrationSensorParams SensorFromMission(const mission::Mission& m);

}  // namespace swima::sim
