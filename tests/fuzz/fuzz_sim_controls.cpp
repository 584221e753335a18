// libFuzzer target: a stream of SimControl samples (rt/swarm/sim_control) through the pond's
// per-sample decision (sim/sim_controls.h), applied as sim_host.cpp applies them. Findings:
// a decision outside the contract (a speed outside [1e-3, 1e6], a kill of an agent
// that does not exist, pause/resume/speed under lockstep, an unknown command accepted) or a
// real-time factor that stops being finite and positive.
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "sim/sim_controls.h"

using swima::fuzz::Finding;
using swima::sim::SimControlAction;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const bool lockstep = in.ConsumeBool();
  const std::size_t agents = in.ConsumeIntegralInRange<std::size_t>(0, 100000);
  double factor = 1.0;
  bool paused = false;
  static const char* const kCommands[] = {"pause", "resume", "speed",  "end", "kill",
                                          "fault", "Pause",  "speed ", ""};
  while (in.remaining_bytes() > 0) {
    std::string text;
    swima::dds::SimControl c{};
    const int how = in.ConsumeIntegralInRange<int>(0, 3);
    if (how == 0) {
      c.command = nullptr;  // a sample whose string field is null
    } else if (how == 1) {
      text = in.ConsumeRandomLengthString(32);
      c.command = text.data();
    } else {
      text = kCommands[in.ConsumeIntegralInRange<std::size_t>(0, std::size(kCommands) - 1)];
      c.command = text.data();
    }
    c.seq = in.ConsumeIntegral<std::uint32_t>();
    c.agent_id = swima::fuzz::HostileId(in);
    c.value = swima::fuzz::HostileDouble(in);

    const auto d = swima::sim::DecideSimControl(c, lockstep, agents);
    const std::string_view cmd = c.command ? std::string_view(c.command) : std::string_view();
    switch (d.action) {
      case SimControlAction::kPause:
      case SimControlAction::kResume:
        if (lockstep) Finding("pause/resume accepted under lockstep");
        if (cmd != "pause" && cmd != "resume") Finding("pause/resume from another command");
        paused = d.action == SimControlAction::kPause;
        break;
      case SimControlAction::kSpeed:
        if (lockstep) Finding("speed accepted under lockstep");
        if (!std::isfinite(d.realtime_factor) ||
            d.realtime_factor < swima::sim::kMinRealtimeFactor ||
            d.realtime_factor > swima::sim::kMaxRealtimeFactor) {
          Finding("speed accepted with factor " + std::to_string(d.realtime_factor));
        }
        factor = d.realtime_factor;
        break;
      case SimControlAction::kKill:
        if (d.agent_id >= agents) Finding("kill of agent " + std::to_string(d.agent_id));
        break;
      case SimControlAction::kEnd:
        if (cmd != "end") Finding("end from another command");
        break;
      case SimControlAction::kRejected:
        if (cmd == "end") Finding("end rejected");
        break;
    }
    if (!std::isfinite(factor) || factor <= 0) Finding("pacing factor broke");
    // the pacing sim_host.cpp does with it, for up to a simulated day since the last anchor:
    // wall_anchor + duration_cast<Clock::duration>(duration<double>((t - t_anchor) / factor))
    // (UBSan's float-cast-overflow reports a wall time that does not fit the clock)
    const double since_anchor_s = in.ConsumeFloatingPointInRange<double>(0.0, 86400.0);
    const auto wall = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(since_anchor_s / factor));
    if (wall.count() < 0 && !paused) Finding("pacing went backwards");
  }
  return 0;
}
