#include "inputs.h"

#include <algorithm>
#include <cmath>

#include "geom/angle.h"

namespace swima::server {

namespace {
// Headings beyond this are not headings (the firmware refuses commands past it too): finite
// but huge ones made tracker_psi - psi_hat infinite and the frame offset NaN, so every later
// command for the agent was NaN (found by fuzz_mission_server_inputs).
constexpr double kMaxHeadingRad = 1e6;

bool IsHeading(double psi_rad) {
  return std::isfinite(psi_rad) && std::fabs(psi_rad) < kMaxHeadingRad;
}
}  // namespace

InputVerdict ApplyPose(const dds::TrackerPose& p, std::vector<AgentView>& agents) {
  if (p.agent_id >= agents.size() || !std::isfinite(p.x_m) || !std::isfinite(p.y_m) ||
      !IsHeading(p.psi_rad) || !std::isfinite(p.stamp_s))
    return InputVerdict::kRejected;
  AgentView& a = agents[p.agent_id];
  if (a.have_pose && p.seq <= a.pose_seq) return InputVerdict::kDuplicate;
  a.have_pose = true;
  a.pose_seq = p.seq;
  a.x = p.x_m;
  a.y = p.y_m;
  a.psi = p.psi_rad;
  return InputVerdict::kApplied;
}

InputVerdict ApplyTelemetry(const dds::AgentTelemetry& t, std::vector<AgentView>& agents) {
  if (t.agent_id >= agents.size() || !IsHeading(t.psi_hat_rad) || !IsHeading(t.psi_d_rad) ||
      !std::isfinite(t.soc) || !std::isfinite(t.battery_v))
    return InputVerdict::kRejected;
  AgentView& a = agents[t.agent_id];
  if (a.have_telemetry && t.seq == a.telemetry_seq) return InputVerdict::kDuplicate;
  a.have_telemetry = true;
  if (t.seq < a.telemetry_seq) return InputVerdict::kStale;  // late (delayed): keep the newer
  a.telemetry_seq = t.seq;
  a.psi_hat = t.psi_hat_rad;
  a.firmware_state = dds::FromWireFirmwareState(t.firmware_state);
  a.soc = t.soc;
  a.battery_v = t.battery_v;
  a.brownouts = t.brownouts;
  a.heading_error_rad = geom::WrapAngle(t.psi_d_rad - t.psi_hat_rad);
  return InputVerdict::kApplied;
}

std::vector<SurveyAgentInput> SurveyInputs(const std::vector<AgentView>& agents, uint64_t step) {
  std::vector<SurveyAgentInput> in(agents.size());
  for (size_t i = 0; i < agents.size(); ++i) {
    const AgentView& a = agents[i];
    in[i].have_pose = a.have_pose && a.have_telemetry;
    in[i].x_m = a.x;
    in[i].y_m = a.y;
    in[i].psi_rad = a.psi;
    in[i].soc = a.soc;
    in[i].health = a.firmware_state;
    in[i].brownouts = a.brownouts;
    in[i].lost = a.have_telemetry && (a.firmware_state == AgentHealth::kBrownedOut ||
                                      a.brownouts > 0 || a.firmware_state == AgentHealth::kOff ||
                                      a.telemetry_seq + 30 < step || a.liveliness_lost);
  }
  return in;
}

dds::HeadingCommand MakeCommand(uint32_t id, AgentView& a, const SurveyCommand& decision,
                                uint64_t step) {
  dds::HeadingCommand cmd{};
  cmd.agent_id = id;
  cmd.seq = static_cast<uint32_t>(step);
  cmd.heading_rad = a.psi_hat;  // no pose yet: hold what it has
  cmd.enable = decision.active;
  if (a.have_pose && a.have_telemetry) {
    UpdateFrameOffset(a.guidance, a.psi, a.psi_hat);
    cmd.heading_rad = ToFirmwareFrame(a.guidance, decision.heading_rad, a.psi_hat);
  }
  return cmd;
}

std::vector<uint32_t> AgentsNeverLocated(const std::vector<AgentView>& agents) {
  std::vector<uint32_t> ids;
  for (size_t i = 0; i < agents.size(); ++i) {
    if (!agents[i].have_pose) ids.push_back(static_cast<uint32_t>(i));
  }
  return ids;
}

}  // namespace swima::server
