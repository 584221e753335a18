// Expanding a placement rule into start poses for any number of agents, so that
// `swarm run mission.yaml --agents N` places N agents by the file's rule.
//
// Every pose returned is inside the pond, at least placement.clearance_m from the walls and
// every obstacle, and at least placement.min_spacing_m from every other pose.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geom/polygon.h"
#include "mission/mission.h"

namespace swima::mission {

// Start poses for agent_count agents by mission.agents.placement. Throws MissionError
// (naming the mission file, the placement's line and `agents.count`) when they do not fit.
std::vector<StartPose> StartPoses(const Mission& mission, std::size_t agent_count);
// Start poses for mission.agents.count agents.
std::vector<StartPose> StartPoses(const Mission& mission);

// The same, without a file: throws std::invalid_argument describing why the agents do not fit.
std::vector<StartPose> ExpandPlacement(const PondConfig& pond, const Placement& placement,
                                       std::size_t agent_count);

// Why an agent cannot start at `position` ("outside the pond", "inside obstacle 'rock'",
// "0.03 m from the pond wall (clearance 0.05 m)", ...); std::nullopt when it can.
std::optional<std::string> WhyPositionBlocked(const PondConfig& pond, geom::Vec2 position,
                                              double clearance_m);

// The first pair (i < j) of positions closer than min_spacing_m; std::nullopt when none.
// Uses a spatial hash: about linear in positions.size().
std::optional<std::pair<std::size_t, std::size_t>> FindTooClosePair(
    const std::vector<geom::Vec2>& positions, double min_spacing_m);

}  // namespace swima::mission
