// Internal to swima_mission: one parser per mission-file section. Each reads its Field,
// validates what it can see (the pond for the sections that depend on it) and throws
// MissionError with the location of the offending node.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "geom/polygon.h"
#include "geom/shapes.h"
#include "mission/detail/yaml_field.h"
#include "mission/mission.h"

namespace swima::mission::detail {

// Limits that keep any input's validation bounded.
inline constexpr std::size_t kMaxPolygonVertices = 10000;
inline constexpr std::size_t kMaxObstacles = 1000;
inline constexpr std::size_t kMaxSources = 1000;
inline constexpr std::size_t kMaxFaults = 100000;

// Lowest measurement rates. The server steers each agent at a point one guidance lookahead
// ahead (2 R = 0.24 m, mission_server/survey.cpp), 8.6 s of travel at the swimmer's 0.028 m/s:
// a tracker slower than one pose per ~10 s steers on poses older than that horizon, and one that
// never measures leaves the server blind. The sensor likewise: below one sample per 10 s (0.28 m
// of lane, over two default swaths) a lane holds fewer samples along it than the lanes across it.
inline constexpr double kMinTrackerRateHz = 0.1;
inline constexpr double kMinSampleRateHz = 0.1;
inline constexpr const char* kRateReason =
    "one measurement per guidance horizon: 0.24 m at 0.028 m/s is 8.6 s";

// Most survey lanes: the region's longer side over the swath (the planner sweeps across the
// narrowest width, so it builds at most this many lanes in any direction). 2000 is twice the
// largest shipped survey (scale_pond: 118 m / 0.12 m = 984 lanes); it keeps the server's
// coverage map (quarter-swath cells over the region's bounding box) within (4 x 2000)^2 = 6.4e7
// cells and the planned lanes of a square region within 2000 lengths of its side (240 km at
// 120 m: a few seconds at the planner's ~10 ms of CPU per planned km, planner_scaling.md).
// A 1e-6 m swath on a 2 m pond (2 million lanes) planned for minutes with no output.
inline constexpr double kMaxSurveyLanes = 2000;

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
