// libFuzzer target: HeadingCommand samples (rt/swarm/heading_command) from a hostile or broken
// mission server, through the pond's router decision (sim/command_router.h: ClassifyCommand,
// OfferCommand) into per-agent mailboxes, and from there into the firmware's own command
// acceptance (agents/firmware: FirmwareTick). Findings: a command accepted for an agent that
// does not exist or with a non-finite heading, a mailbox that goes back in sequence, and a
// firmware state whose psi_d, psi_e, integral or duty cycles stop being finite and in range,
// whatever the headings (NaN, inf, huge), the ids and the sequence numbers (repeats, wraps).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "agents/firmware/firmware.h"
#include "fuzz_support.h"
#include "sim/command_router.h"

using swima::fuzz::Finding;
namespace fw = swima::firmware;

namespace {

void CheckFirmware(const fw::FirmwareParams& p, const fw::FirmwareState& s) {
  if (!std::isfinite(s.psi_d_rad) || std::fabs(s.psi_d_rad) >= 1e6) {
    Finding("firmware psi_d = " + std::to_string(s.psi_d_rad));
  }
  if (!std::isfinite(s.psi_e_rad) || std::fabs(s.psi_e_rad) > 3.1416) {
    Finding("firmware psi_e = " + std::to_string(s.psi_e_rad));
  }
  if (!std::isfinite(s.psi_hat_rad) || !std::isfinite(s.error_integral_rad_s) ||
      !std::isfinite(s.u_psi)) {
    Finding("firmware estimate or integral not finite");
  }
  for (int k = 0; k < 2; ++k) {
    if (!(s.u[k] >= 0.0 && s.u[k] <= p.duty_abs_max)) Finding("duty cycle out of range");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const auto agents = in.ConsumeIntegralInRange<std::uint32_t>(1, 8);
  std::vector<fw::CommandMailbox> boxes(agents);
  std::vector<fw::FirmwareState> states(agents);
  fw::FirmwareParams p = fw::MakeDefaultFirmwareParams();
  if (in.ConsumeBool()) {  // the swarm missions' link failsafe
    p.failsafe_hold_s = 0.05;
    p.failsafe_stop_s = 0.05;
  }
  // boot every agent's firmware first (power-up timer, gyro calibration)
  fw::HalOutput out;
  for (auto& s : states) {
    while (s.mode == fw::FirmwareMode::kBooting && s.tick < 10000) {
      fw::FirmwareTick(p, s, fw::HalInput{}, out);
    }
  }

  while (in.remaining_bytes() > 0) {
    if (in.ConsumeIntegralInRange<int>(0, 3) != 0) {
      // a sample arrives
      swima::dds::HeadingCommand c{};
      c.agent_id = swima::fuzz::HostileId(in);
      c.seq = in.ConsumeBool() ? in.ConsumeIntegral<std::uint32_t>()
                               : UINT32_MAX - in.ConsumeIntegralInRange<std::uint32_t>(0, 3);
      c.heading_rad = swima::fuzz::HostileDouble(in);
      c.enable = in.ConsumeBool();
      const auto verdict = swima::sim::ClassifyCommand(c, agents);
      if (verdict != swima::sim::CommandVerdict::kAccepted) continue;
      if (c.agent_id >= agents) Finding("command for agent " + std::to_string(c.agent_id));
      if (!std::isfinite(c.heading_rad)) Finding("non-finite heading accepted by the router");
      fw::CommandMailbox& box = boxes[c.agent_id];
      const fw::CommandMailbox before = box;
      swima::sim::OfferCommand(c, box);
      if (before.fresh && box.seq < before.seq) Finding("mailbox went back in sequence");
      continue;
    }
    // a firmware tick for one agent, with what its mailbox holds, and a gyro reading
    const auto i = in.ConsumeIntegralInRange<std::uint32_t>(0, agents - 1);
    fw::HalInput hal;
    hal.gyro_z_counts = in.ConsumeIntegral<std::int16_t>();
    hal.command = boxes[i];
    boxes[i].fresh = false;
    const int ticks = in.ConsumeIntegralInRange<int>(1, 200);
    for (int k = 0; k < ticks; ++k) {
      fw::FirmwareTick(p, states[i], hal, out);
      hal.command.fresh = false;
      CheckFirmware(p, states[i]);
    }
    (void)fw::FirmwareReport(states[i]);
  }
  return 0;
}
