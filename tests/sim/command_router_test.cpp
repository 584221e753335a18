// CommandRouter (sim/command_router.h): the pure checks, and the router over real DDS (a
// server-side writer on a test domain, the pond's reader routing by agent_id).
#include "sim/command_router.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "dds/participant.h"
#include "dds/writer.h"
#include "tests/dds/test_domain.h"

namespace swima::sim {
namespace {

using namespace std::chrono_literals;

constexpr auto kTimeout = 10s;  // a bound on discovery and delivery, not a timing assertion

dds::HeadingCommand Command(uint32_t agent, uint32_t seq, double heading_rad) {
  dds::HeadingCommand c{};
  c.agent_id = agent;
  c.seq = seq;
  c.heading_rad = heading_rad;
  c.enable = true;
  return c;
}

TEST(ClassifyCommand, AcceptsFiniteForAnAgentOfThePond) {
  EXPECT_EQ(ClassifyCommand(Command(2, 1, 0.5), 3), CommandVerdict::kAccepted);
  EXPECT_EQ(ClassifyCommand(Command(3, 1, 0.5), 3), CommandVerdict::kUnknownAgent);
  EXPECT_EQ(ClassifyCommand(Command(0, 1, std::numeric_limits<double>::quiet_NaN()), 3),
            CommandVerdict::kNonFinite);
  EXPECT_EQ(ClassifyCommand(Command(0, 1, -std::numeric_limits<double>::infinity()), 3),
            CommandVerdict::kNonFinite);
}

TEST(OfferCommand, KeepsTheNewestUntilCollected) {
  firmware::CommandMailbox box;
  OfferCommand(Command(0, 5, 1.0), box);
  EXPECT_TRUE(box.fresh);
  EXPECT_EQ(box.seq, 5u);
  OfferCommand(Command(0, 4, 2.0), box);  // older: ignored
  EXPECT_EQ(box.heading_rad, 1.0);
  OfferCommand(Command(0, 6, 3.0), box);
  EXPECT_EQ(box.heading_rad, 3.0);
  box.fresh = false;  // ticked: the firmware checks the order itself from here
  OfferCommand(Command(0, 2, 4.0), box);
  EXPECT_TRUE(box.fresh);
  EXPECT_EQ(box.heading_rad, 4.0);
}

TEST(CommandRouter, RoutesByAgentAndCountsOverDds) {
  dds::testing::TestDomain domain;
  dds::Participant pond(domain.id(), "pond");
  dds::Participant server(domain.id(), "server");
  CommandRouter router(pond, 2);
  dds::Writer<dds::HeadingCommand> writer(server);
  ASSERT_TRUE(writer.WaitForSubscriptions(1, kTimeout));
  EXPECT_TRUE(router.MatchedWithServer());
  // one sample per agent (the topic keeps the last command of each agent)
  writer.Write(Command(0, 1, 0.25));
  writer.Write(Command(1, 1, std::numeric_limits<double>::quiet_NaN()));
  writer.Write(Command(7, 1, 0.0));
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  for (router.Poll();
       router.counters(0).received + router.counters(1).received + router.unknown_agent() < 3 &&
       std::chrono::steady_clock::now() < deadline;
       router.Poll())
    router.WaitForData(100ms);
  EXPECT_EQ(router.counters(0).received, 1u);
  EXPECT_EQ(router.counters(0).newest_seq, 1u);
  EXPECT_EQ(router.counters(1).received, 1u);
  EXPECT_EQ(router.counters(1).rejected_nonfinite, 1u);
  EXPECT_EQ(router.counters(1).newest_seq, 0u);  // the NaN one never reaches the mailbox
  EXPECT_FALSE(router.Collect(1).fresh);
  EXPECT_EQ(router.unknown_agent(), 1u);
  EXPECT_EQ(router.nonfinite_total(), 1u);
  const firmware::CommandMailbox box0 = router.Collect(0);
  EXPECT_TRUE(box0.fresh);
  EXPECT_EQ(box0.heading_rad, 0.25);
  EXPECT_FALSE(router.Collect(0).fresh);  // collected once
  writer.Write(Command(0, 2, 0.5));
  const auto again = std::chrono::steady_clock::now() + kTimeout;
  for (router.Poll(); router.counters(0).received < 2 && std::chrono::steady_clock::now() < again;
       router.Poll())
    router.WaitForData(100ms);
  EXPECT_EQ(router.counters(0).newest_seq, 2u);
  router.Discard(0);  // lost on the radio link
  EXPECT_FALSE(router.Collect(0).fresh);
}

}  // namespace
}  // namespace swima::sim
