#include "recorder/offered_qos.h"

#include "gtest/gtest.h"

namespace swima::recorder {
namespace {

// rmw's enums: history 1 keep-last / 2 keep-all, reliability 1 reliable, durability
// 1 transient-local / 2 volatile, liveliness 1 automatic / 3 manual-by-topic.
TEST(OfferedQos, SamplesAreKeepAllTransientLocal) {
  const std::string y = OfferedQosProfilesYaml(dds::qos::PollutionSample().Policies());
  EXPECT_EQ(y.rfind("- history: 2\n  depth: 0\n  reliability: 1\n  durability: 1\n", 0), 0u) << y;
  EXPECT_NE(y.find("  liveliness: 1\n"), std::string::npos) << y;
  EXPECT_NE(y.find("avoid_ros_namespace_conventions: false"), std::string::npos) << y;
}

TEST(OfferedQos, TelemetryHasItsManualLivelinessLease) {
  const std::string y = OfferedQosProfilesYaml(dds::qos::Telemetry().Policies());
  // keyless: one history for every agent an agent-topic writer handles (qos::AgentTopicDepth)
  EXPECT_EQ(y.rfind("- history: 1\n  depth: 1024\n  reliability: 1\n  durability: 2\n", 0), 0u)
      << y;
  EXPECT_NE(y.find("  liveliness: 3\n  liveliness_lease_duration:\n    sec: 2\n    nsec: 0\n"),
            std::string::npos)
      << y;
}

TEST(OfferedQos, ClockKeepsLastEight) {
  const std::string y = OfferedQosProfilesYaml(dds::qos::Clock().Policies());
  EXPECT_NE(y.find("  depth: 8\n"), std::string::npos) << y;
  EXPECT_NE(y.find("lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n"), std::string::npos);
}

}  // namespace
}  // namespace swima::recorder
