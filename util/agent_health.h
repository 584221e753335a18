// An agent's health as the agent reports it, the wire carries it (AgentTelemetry's
// firmware_state, whose values dds/topic_traits.h checks against the IDL's constants), the
// server counts it and the renderer colours it. The one copy of this vocabulary.
#pragma once

#include <cstdint>

namespace swima {

enum class AgentHealth : uint8_t {
  kRunning = 0,     // firmware in control (or holding a heading without a link)
  kBrownedOut = 1,  // supply below the regulator's dropout: the MCU is reset
  kBooting = 2,     // power-up timer and gyro calibration
  kFailsafe = 3,    // link lost: holding the last heading or tails off
  kOff = 4,         // switched off or removed (kill fault, retrieved)
};

inline constexpr AgentHealth kLastAgentHealth = AgentHealth::kOff;

// The lowercase name used in telemetry.csv, report.json and the web UI's state.
constexpr const char* AgentHealthName(AgentHealth h) {
  switch (h) {
    case AgentHealth::kRunning:
      return "running";
    case AgentHealth::kBrownedOut:
      return "browned_out";
    case AgentHealth::kBooting:
      return "booting";
    case AgentHealth::kFailsafe:
      return "failsafe";
    case AgentHealth::kOff:
      return "off";
  }
  return "unknown";
}

}  // namespace swima
