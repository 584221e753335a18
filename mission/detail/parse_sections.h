// Internal to swima_mission: one parser per mission-file section. Each reads its Field,
// validates what it can see (the pond for the sections that depend on it) and throws
// MissionError with the location of the offending node.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mission/detail/yaml_field.h"
#include "mission/geometry.h"
#include "mission/mission.h"

namespace swima::mission::detail {

// Limits that keep any input's validation bounded.
inline constexpr std::size_t kMaxPolygonVertices = 10000;
inline constexpr std::size_t kMaxObstacles = 1000;
inline constexpr std::size_t kMaxSources = 1000;
inline constexpr std::size_t kMaxFaults = 100000;

// A shape: a list of [x, y] points, or a mapping with exactly one of points, rectangle,
// rounded_rectangle, ellipse, circle. Returns a simple counter-clockwise polygon.
geom::Polygon ParseShape(const Field& field);

ClockConfig ParseClock(const Field& field);
PondConfig ParsePond(const Field& field);
AgentsConfig ParseAgents(const Field& field, const PondConfig& pond);
PollutionConfig ParsePollution(const Field& field, const PondConfig& pond);
SurveyConfig ParseSurvey(const Field& field, const PondConfig& pond);
EndConfig ParseEnd(const Field& field);
OutputConfig ParseOutputs(const Field& field);
std::vector<Fault> ParseFaults(const Field& field, std::size_t agent_count, double max_time_s);

// Checks a fault's agent index against an agent count; returns the problem or "".
std::string FaultAgentProblem(const Fault& fault, std::size_t agent_count);

}  // namespace swima::mission::detail
