// What the server knows, as a scene for the renderer: pond, tracked agents with trails,
// battery and firmware state, planned paths and lanes, the pollution estimate.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "inputs.h"
#include "mission/mission.h"
#include "swima/render/scene.h"
#include "util/agent_health.h"

namespace swima::server {

struct AgentDisplay {
  bool seen = false;
  double x_m = 0, y_m = 0, psi_rad = 0;
  double soc = 1.0;
  AgentHealth firmware_state = AgentHealth::kBooting;
  std::deque<geom::Vec2> trail;  // newest last
};

// Keeps a trail of at most `max_points` positions, one per call.
void PushTrail(AgentDisplay& a, size_t max_points);

// A trail point every kTrailEverySteps steps, at most kTrailMaxPoints of them (at 0.1 s steps:
// the last 200 s).
inline constexpr uint64_t kTrailEverySteps = 5;
inline constexpr size_t kTrailMaxPoints = 400;

// Each agent's display after `step`, from what the server knows of it: pose, charge, firmware
// state, and a trail point when the step is a trail step. `display` has one entry per agent.
void ShowAgents(const std::vector<AgentView>& agents, uint64_t step,
                std::vector<AgentDisplay>& display);

// `paths` and `lanes` may be empty.
render::Scene BuildScene(const mission::Mission& m, const std::vector<AgentDisplay>& agents,
                         double sim_time_s, const std::string& title,
                         std::vector<render::PlannedPath> paths = {},
                         std::vector<geom::Segment> lanes = {});

}  // namespace swima::server
