#include "util/agent_health.h"

#include <gtest/gtest.h>

#include <string>

namespace swima {
namespace {

// The names are what telemetry.csv, report.json and the web UI carry: changing one changes
// every output file.
TEST(AgentHealthName, NamesEveryValue) {
  EXPECT_STREQ(AgentHealthName(AgentHealth::kRunning), "running");
  EXPECT_STREQ(AgentHealthName(AgentHealth::kBrownedOut), "browned_out");
  EXPECT_STREQ(AgentHealthName(AgentHealth::kBooting), "booting");
  EXPECT_STREQ(AgentHealthName(AgentHealth::kFailsafe), "failsafe");
  EXPECT_STREQ(AgentHealthName(AgentHealth::kOff), "off");
}

TEST(AgentHealthName, ValuesPastTheLastAreUnknown) {
  const auto past = static_cast<AgentHealth>(static_cast<uint8_t>(kLastAgentHealth) + 1);
  EXPECT_STREQ(AgentHealthName(past), "unknown");
}

}  // namespace
}  // namespace swima
