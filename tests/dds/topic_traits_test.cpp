// dds/topic_traits.h: the firmware_state field carries an AgentHealth and reads back the same;
// a value no agent sends reads as off.
#include "dds/topic_traits.h"

#include <gtest/gtest.h>

namespace swima::dds {
namespace {

TEST(FirmwareStateWire, EveryHealthRoundTrips) {
  for (uint8_t v = 0; v <= static_cast<uint8_t>(kLastAgentHealth); ++v) {
    const AgentHealth h = static_cast<AgentHealth>(v);
    EXPECT_EQ(FromWireFirmwareState(ToWireFirmwareState(h)), h) << AgentHealthName(h);
  }
}

TEST(FirmwareStateWire, FailsafeIsTheIdlConstant) {
  EXPECT_EQ(ToWireFirmwareState(AgentHealth::kFailsafe),
            swarm_msgs_msg_AgentTelemetry_Constants_FIRMWARE_FAILSAFE);
}

TEST(FirmwareStateWire, ValuesPastTheLastReadAsOff) {
  EXPECT_EQ(FromWireFirmwareState(5), AgentHealth::kOff);
  EXPECT_EQ(FromWireFirmwareState(255), AgentHealth::kOff);
}

}  // namespace
}  // namespace swima::dds
