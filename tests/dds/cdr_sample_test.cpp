// FromCdr: the bytes a RawReader took are the sample that was written; bytes cut short are
// refused, and so is a type with strings (it would need freeing).
#include "dds/cdr_sample.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <vector>

#include "dds/participant.h"
#include "dds/raw_reader.h"
#include "dds/writer.h"
#include "tests/dds/take_raw.h"
#include "tests/dds/test_domain.h"

namespace swima::dds {
namespace {

using namespace std::chrono_literals;
using testing::TakeRaw;
using testing::TestDomain;

TEST(FromCdr, TheTakenBytesAreTheWrittenSample) {
  TestDomain domain;
  Participant p(domain.id(), "cdr");
  RawReader reader = RawReader::For<AgentTelemetry>(p, TopicTraits<AgentTelemetry>::DefaultQos());
  Writer<AgentTelemetry> writer(p);
  ASSERT_TRUE(writer.WaitForSubscriptions(1, 10s));
  // agent_id, seq, time_s, psi_hat, psi_dot_hat, psi_d, u1, u2, battery_v, soc, state, ...
  const AgentTelemetry t{5, 42, 4.2, -1.25, 0, 0, 0, 0, 0, 0.75, 3, 0, 9};
  writer.Write(t);
  const std::vector<RawSample> got = TakeRaw(reader, 1);
  ASSERT_EQ(got.size(), 1u);
  const AgentTelemetry back = FromCdr<AgentTelemetry>(got[0].cdr);
  EXPECT_EQ(back.agent_id, 5u);
  EXPECT_EQ(back.seq, 42u);
  EXPECT_EQ(back.time_s, 4.2);
  EXPECT_EQ(back.psi_hat_rad, -1.25);
  EXPECT_EQ(back.soc, 0.75);
  EXPECT_EQ(back.firmware_state, 3);
  EXPECT_EQ(back.commands_rejected, 9u);
  std::vector<uint8_t> cut = got[0].cdr;
  cut.resize(cut.size() / 2);
  EXPECT_THROW(FromCdr<AgentTelemetry>(cut), std::invalid_argument);
  EXPECT_THROW(FromCdr<MissionStatus>(got[0].cdr), std::logic_error);
}

}  // namespace
}  // namespace swima::dds
