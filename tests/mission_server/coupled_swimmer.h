// Test support: Swimas of the real models (Table I firmware, battery, power path, SMA tails) in a
// Box2D pond, stepped by the swarm's own agent-world coupling (sim/agent_coupling.h) and
// driven through the server's own inputs (mission_server/inputs.h): tracker poses and
// telemetry in, heading commands out, every 0.1 s like the lockstep pond. No DDS.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "mission/mission.h"
#include "mission_server/inputs.h"
#include "sim/agent_coupling.h"
#include "world/pond.h"

namespace swima::testing {

class CoupledSwimmers {
 public:
  // The mission's pond and agents (sim/mission_setup.h), at its start poses.
  explicit CoupledSwimmers(const mission::Mission& m);

  // One 0.1 s pond step with `decisions` (pond-frame headings) sent to the agents.
  void Step(const std::vector<server::SurveyCommand>& decisions);
  // The survey's inputs now, as the server builds them from the samples of the last step.
  std::vector<server::SurveyAgentInput> Inputs() const;

  double t_s() const { return t_s_; }
  size_t size() const { return agents_.size(); }
  const AgentState& agent(size_t i) const { return agents_[i]; }
  AgentState& agent(size_t i) { return agents_[i]; }
  world::BodyState body(size_t i) const { return pond_->State(bodies_[i]); }

 private:
  AgentDef def_;
  std::unique_ptr<world::Pond> pond_;
  std::vector<world::BodyId> bodies_;
  std::vector<AgentState> agents_;
  std::vector<coupling::CouplingState> coupling_;
  std::vector<server::AgentView> views_;
  uint64_t ticks_per_physics_ = 1;
  uint64_t step_ = 0;
  double t_s_ = 0;
};

// A 2.5 m tank (experiments/: the paper does not give its size) with one Swima of a
// `capacity_mah` cell at (x_m, y_m) heading +x, and `survey_yaml` (a `survey:` block, or "").
mission::Mission OneSwimaTank(double capacity_mah, double x_m, double y_m,
                              const std::string& survey_yaml);

// Heading commands along a circle of 0.5 m about `centre_m`, ahead of the agent (pure
// pursuit): closed-loop swimming with turns, as on a survey, until the caller stops.
server::SurveyCommand CircleCommand(const world::BodyState& b, geom::Vec2 centre_m);

}  // namespace swima::testing
