// libFuzzer target: the mission server's handlers of what agents and the tracker publish
// (mission_server/inputs.h): TrackerPose, AgentTelemetry and PollutionSample samples with
// hostile ids, sequence numbers (repeats, going back, wrapping) and values (NaN, inf, huge),
// into the server's view of the agents, then the survey's inputs and the heading commands
// built from that view. Findings: a sample of an unknown agent or with non-finite values
// taken in, a view or a survey input that stops being finite, a repeated (agent, seq) sample
// stored twice, a heading command that is not finite, a sample located at a non-finite
// position or one the store does not hold (SampleLocator, as the server feeds it).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fuzz_support.h"
#include "mission_server/inputs.h"
#include "mission_server/sample_locator.h"

using swima::fuzz::Finding;
using swima::fuzz::HostileDouble;
using swima::fuzz::HostileId;
using swima::server::InputVerdict;

namespace {

// a heading the server takes in: finite and below the firmware's own 1e6 rad bound
bool IsHeading(double psi_rad) {
  return std::isfinite(psi_rad) && std::fabs(psi_rad) < 1e6;
}

void CheckView(const swima::server::AgentView& a) {
  const double values[] = {a.x, a.y, a.psi, a.psi_hat, a.soc, a.battery_v, a.heading_error_rad};
  for (const double v : values) {
    if (!std::isfinite(v)) Finding("agent view holds a non-finite value");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const auto n = in.ConsumeIntegralInRange<std::uint32_t>(1, 8);
  std::vector<swima::server::AgentView> agents(n);
  swima::server::SampleStore samples(n);
  swima::server::SampleLocator locator(n, 0.5, 150.0);
  std::vector<swima::server::SampleLocator::Located> located;
  const auto check_located = [&]() {
    for (const auto& l : located) {
      if (!std::isfinite(l.x_m) || !std::isfinite(l.y_m))
        Finding("sample located at non-finite x, y");
      if (!samples.SetPosition(l.agent_id, l.seq, l.x_m, l.y_m))
        Finding("located a sample not stored");
    }
    located.clear();
  };
  std::set<std::pair<std::uint32_t, std::uint32_t>> stored;
  std::uint64_t step = 0;

  while (in.remaining_bytes() > 0) {
    switch (in.ConsumeIntegralInRange<int>(0, 3)) {
      case 0: {
        swima::dds::TrackerPose p{};
        p.agent_id = HostileId(in);
        p.seq = in.ConsumeIntegral<std::uint32_t>();
        p.stamp_s = HostileDouble(in);
        p.x_m = HostileDouble(in);
        p.y_m = HostileDouble(in);
        p.psi_rad = HostileDouble(in);
        const InputVerdict v = swima::server::ApplyPose(p, agents);
        const bool valid = p.agent_id < n && std::isfinite(p.x_m) && std::isfinite(p.y_m) &&
                           IsHeading(p.psi_rad) && std::isfinite(p.stamp_s);
        if (v != InputVerdict::kRejected && !valid) Finding("bad tracker pose taken in");
        if (valid) CheckView(agents[p.agent_id]);
        if (v == InputVerdict::kApplied)
          locator.AddPose(p.agent_id, p.stamp_s, p.x_m, p.y_m, located);
        check_located();
        break;
      }
      case 1: {
        swima::dds::AgentTelemetry t{};
        t.agent_id = HostileId(in);
        t.seq = in.ConsumeIntegral<std::uint32_t>();
        t.time_s = HostileDouble(in);
        t.psi_hat_rad = HostileDouble(in);
        t.psi_dot_hat_rad_s = HostileDouble(in);
        t.psi_d_rad = HostileDouble(in);
        t.u1 = HostileDouble(in);
        t.u2 = HostileDouble(in);
        t.battery_v = HostileDouble(in);
        t.soc = HostileDouble(in);
        t.firmware_state = in.ConsumeIntegral<std::uint8_t>();
        const InputVerdict v = swima::server::ApplyTelemetry(t, agents);
        const bool valid = t.agent_id < n && IsHeading(t.psi_hat_rad) && IsHeading(t.psi_d_rad) &&
                           std::isfinite(t.soc) && std::isfinite(t.battery_v);
        if (v != InputVerdict::kRejected && !valid) Finding("bad telemetry taken in");
        if (valid) CheckView(agents[t.agent_id]);
        break;
      }
      case 2: {
        swima::dds::PollutionSample s{};
        s.agent_id = HostileId(in);
        s.seq = in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint32_t>(0, 4)
                                 : in.ConsumeIntegral<std::uint32_t>();
        s.time_s = HostileDouble(in);
        s.reading = HostileDouble(in);
        const std::size_t before = samples.size();
        const InputVerdict v = samples.Add(s);
        const bool valid = s.agent_id < n && std::isfinite(s.reading) && std::isfinite(s.time_s);
        if (v != InputVerdict::kRejected && !valid) Finding("bad pollution sample taken in");
        const bool fresh = valid && stored.insert({s.agent_id, s.seq}).second;
        if ((v == InputVerdict::kApplied) != fresh)
          Finding("sample store kept a repeat or lost one");
        if (samples.size() != before + (fresh ? 1 : 0)) Finding("sample store size is off");
        if (v == InputVerdict::kApplied) locator.AddSample(s.agent_id, s.seq, s.time_s, located);
        check_located();
        break;
      }
      default: {
        // one server step: the survey's inputs, then a command for every agent
        step += in.ConsumeIntegralInRange<std::uint64_t>(0, 1000);
        const auto inputs = swima::server::SurveyInputs(agents, step);
        if (inputs.size() != n) Finding("survey inputs for the wrong number of agents");
        for (std::uint32_t i = 0; i < n; ++i) {
          if (inputs[i].have_pose &&
              (!std::isfinite(inputs[i].x_m) || !std::isfinite(inputs[i].y_m) ||
               !std::isfinite(inputs[i].psi_rad))) {
            Finding("survey input with a non-finite pose");
          }
          swima::server::SurveyCommand decision;
          decision.active = in.ConsumeBool();
          decision.heading_rad = in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
          const swima::dds::HeadingCommand c =
              swima::server::MakeCommand(i, agents[i], decision, step);
          if (c.agent_id != i) Finding("command for another agent");
          if (!std::isfinite(c.heading_rad)) {
            Finding("non-finite heading command: " + std::to_string(c.heading_rad));
          }
        }
        break;
      }
    }
  }
  return 0;
}
