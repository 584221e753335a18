#include "frame_builder.h"

namespace swima::server {

void PushTrail(AgentDisplay& a, size_t max_points) {
  if (!a.seen) return;
  a.trail.push_back({a.x_m, a.y_m});
  while (a.trail.size() > max_points) a.trail.pop_front();
}

void ShowAgents(const std::vector<AgentView>& agents, uint64_t step,
                std::vector<AgentDisplay>& display) {
  for (size_t i = 0; i < display.size(); ++i) {
    AgentDisplay& d = display[i];
    const AgentView& a = agents[i];
    d.seen = a.have_pose;
    d.x_m = a.x;
    d.y_m = a.y;
    d.psi_rad = a.psi;
    d.soc = a.soc;
    d.firmware_state = a.firmware_state;
    if (step % kTrailEverySteps == 0) PushTrail(d, kTrailMaxPoints);
  }
}

render::Scene BuildScene(const mission::Mission& m, const std::vector<AgentDisplay>& agents,
                         double sim_time_s, const std::string& title,
                         std::vector<render::PlannedPath> paths, std::vector<geom::Segment> lanes) {
  render::Scene s;
  s.paths = std::move(paths);
  s.lanes = std::move(lanes);
  s.pond = m.pond.boundary;
  for (const auto& ob : m.pond.obstacles) s.obstacles.push_back(ob.polygon);
  s.agents.reserve(agents.size());
  for (size_t i = 0; i < agents.size(); ++i) {
    const AgentDisplay& a = agents[i];
    if (!a.seen) continue;
    render::AgentView v;
    v.id = static_cast<uint32_t>(i);
    v.x_m = a.x_m;
    v.y_m = a.y_m;
    v.psi_rad = a.psi_rad;
    v.battery_soc = a.soc;
    v.firing_tail = render::FiringTail::kNone;
    v.firmware_state = a.firmware_state;
    v.trail.assign(a.trail.begin(), a.trail.end());
    s.agents.push_back(std::move(v));
  }
  s.time_s = sim_time_s;
  s.title = title;
  return s;
}

}  // namespace swima::server
