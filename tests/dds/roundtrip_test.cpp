// Every topic type over real DDS on loopback: a writer in one participant, a reader in another.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "dds/c_fields.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/writer.h"
#include "tests/dds/test_domain.h"

namespace swima::dds {
namespace {

using namespace std::chrono_literals;
using testing::TestDomain;

constexpr auto kTimeout = 10s;  // a bound on discovery and delivery, not a timing assertion

// Two participants on a fresh domain.
struct Pair {
  TestDomain domain;
  Participant sender{domain.id(), "sender"};
  Participant receiver{domain.id(), "receiver"};
};

// Takes until `count` valid samples arrived or the timeout passed.
template <TopicType T>
std::vector<Sample<T>> TakeValid(Reader<T>& reader, std::size_t count) {
  std::vector<Sample<T>> out;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  while (out.size() < count && std::chrono::steady_clock::now() < deadline) {
    if (!reader.WaitForData(100ms)) continue;
    for (auto& s : reader.Take()) {
      if (s.valid()) out.push_back(std::move(s));
    }
  }
  return out;
}

// Writes `sent` and returns what the other participant received.
template <TopicType T>
Sample<T> RoundTrip(Pair& pair, const T& sent) {
  Writer<T> writer(pair.sender);
  Reader<T> reader(pair.receiver);
  EXPECT_TRUE(writer.WaitForSubscriptions(1, kTimeout));
  EXPECT_TRUE(reader.WaitForPublications(1, kTimeout));
  writer.Write(sent);
  auto samples = TakeValid(reader, 1);
  if (samples.size() != 1) {
    ADD_FAILURE() << "received " << samples.size() << " samples on " << writer.topic_name();
    return Sample<T>();
  }
  EXPECT_EQ(samples[0].info().instance_state, InstanceState::kAlive);
  EXPECT_EQ(samples[0].info().publication_handle, writer.InstanceHandle());
  return std::move(samples[0]);
}

TEST(DdsRoundTrip, AgentTelemetry) {
  Pair pair;
  AgentTelemetry sent{};
  sent.agent_id = 17;
  sent.seq = 4;
  sent.time_s = 12.5;
  sent.psi_hat_rad = 0.25;
  sent.psi_dot_hat_rad_s = -0.125;
  sent.psi_d_rad = 1.5;
  sent.u1 = 0.75;
  sent.u2 = 0.5;
  sent.battery_v = 3.7;
  sent.soc = 0.9;
  sent.firmware_state = ToWireFirmwareState(AgentHealth::kFailsafe);
  sent.brownouts = 2;
  sent.commands_rejected = 9;
  const auto got = RoundTrip(pair, sent);
  const AgentTelemetry& r = got.data();
  EXPECT_EQ(r.agent_id, 17u);
  EXPECT_EQ(r.seq, 4u);
  EXPECT_EQ(r.time_s, 12.5);
  EXPECT_EQ(r.psi_hat_rad, 0.25);
  EXPECT_EQ(r.psi_dot_hat_rad_s, -0.125);
  EXPECT_EQ(r.psi_d_rad, 1.5);
  EXPECT_EQ(r.u1, 0.75);
  EXPECT_EQ(r.u2, 0.5);
  EXPECT_EQ(r.battery_v, 3.7);
  EXPECT_EQ(r.soc, 0.9);
  EXPECT_EQ(r.firmware_state, 3);
  EXPECT_EQ(r.brownouts, 2u);
  EXPECT_EQ(r.commands_rejected, 9u);
}

TEST(DdsRoundTrip, TrackerPose) {
  Pair pair;
  TrackerPose sent{7, 100, 3.25, 0.5, -1.25, 3.0};
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(got.data().agent_id, 7u);
  EXPECT_EQ(got.data().seq, 100u);
  EXPECT_EQ(got.data().stamp_s, 3.25);
  EXPECT_EQ(got.data().x_m, 0.5);
  EXPECT_EQ(got.data().y_m, -1.25);
  EXPECT_EQ(got.data().psi_rad, 3.0);
}

TEST(DdsRoundTrip, HeadingCommand) {
  Pair pair;
  HeadingCommand sent{5, 8, -2.0, true};
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(got.data().agent_id, 5u);
  EXPECT_EQ(got.data().seq, 8u);
  EXPECT_EQ(got.data().heading_rad, -2.0);
  EXPECT_TRUE(got.data().enable);
}

TEST(DdsRoundTrip, PollutionSample) {
  Pair pair;
  PollutionSample sent{11, 3, 60.0, 0.42};
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(got.data().agent_id, 11u);
  EXPECT_EQ(got.data().seq, 3u);
  EXPECT_EQ(got.data().time_s, 60.0);
  EXPECT_EQ(got.data().reading, 0.42);
}

TEST(DdsRoundTrip, MissionStatusWithStrings) {
  Pair pair;
  std::string phase = "survey";
  std::string end_reason = "coverage reached 95 % \xc3\xa9";  // UTF-8 passes through
  MissionStatus sent{};
  sent.time_s = 300.0;
  sent.phase = BorrowString(phase);
  sent.coverage_fraction = 0.95;
  sent.map_nrmse = 0.08;
  sent.agents_alive = 48;
  sent.agents_total = 50;
  sent.done = true;
  sent.end_reason = BorrowString(end_reason);
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(got.data().time_s, 300.0);
  EXPECT_EQ(ViewString(got.data().phase), phase);
  EXPECT_NE(got.data().phase, phase.data());  // the reader owns its copy
  EXPECT_EQ(got.data().coverage_fraction, 0.95);
  EXPECT_EQ(got.data().map_nrmse, 0.08);
  EXPECT_EQ(got.data().agents_alive, 48u);
  EXPECT_EQ(got.data().agents_total, 50u);
  EXPECT_TRUE(got.data().done);
  EXPECT_EQ(ViewString(got.data().end_reason), end_reason);
}

TEST(DdsRoundTrip, MissionStatusEmptyStrings) {
  Pair pair;
  std::string empty;
  MissionStatus sent{};
  sent.phase = BorrowString(empty);
  sent.end_reason = BorrowString(empty);
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(ViewString(got.data().phase), "");
  EXPECT_EQ(ViewString(got.data().end_reason), "");
}

TEST(DdsRoundTrip, FrameOfOneMegabyte) {
  Pair pair;
  std::vector<uint8_t> pixels(1 << 20);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    pixels[i] = static_cast<uint8_t>((i * 2654435761u) >> 24);
  }
  std::string encoding = "png";
  Frame sent{};
  sent.seq = 9;
  sent.time_s = 1.5;
  sent.width = 1024;
  sent.height = 768;
  sent.encoding = BorrowString(encoding);
  sent.data = BorrowOctets(pixels);
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(got.data().seq, 9u);
  EXPECT_EQ(got.data().time_s, 1.5);
  EXPECT_EQ(got.data().width, 1024u);
  EXPECT_EQ(got.data().height, 768u);
  EXPECT_EQ(ViewString(got.data().encoding), "png");
  const auto bytes = ViewOctets(got.data().data);
  ASSERT_EQ(bytes.size(), pixels.size());
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), pixels.begin()));
}

TEST(DdsRoundTrip, SeveralFramesInARowAllArriveWhenReadPromptly) {
  Pair pair;
  Writer<Frame> writer(pair.sender);
  Reader<Frame> reader(pair.receiver);
  ASSERT_TRUE(writer.WaitForSubscriptions(1, kTimeout));
  std::vector<uint8_t> pixels(1 << 20, 0x5a);
  std::string encoding = "jpeg";
  uint32_t last_seq = 0;
  for (uint32_t seq = 1; seq <= 5; ++seq) {
    Frame frame{};
    frame.seq = seq;
    frame.encoding = BorrowString(encoding);
    frame.data = BorrowOctets(pixels);
    writer.Write(frame);
    // keep-last 1: wait for this frame before writing the next, then it cannot be replaced
    for (const auto& s : TakeValid(reader, 1)) {
      EXPECT_EQ(s.data().data._length, pixels.size());
      last_seq = s.data().seq;
    }
    EXPECT_EQ(last_seq, seq);
  }
}

TEST(DdsRoundTrip, Clock) {
  Pair pair;
  Clock sent{1234567890123ull, 61.25, true, 50, 49};
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(got.data().step, 1234567890123ull);
  EXPECT_EQ(got.data().time_s, 61.25);
  EXPECT_TRUE(got.data().paused);
  EXPECT_EQ(got.data().poses_published, 50u);
  EXPECT_EQ(got.data().telemetry_published, 49u);
}

TEST(DdsRoundTrip, StepAck) {
  Pair pair;
  StepAck sent{42, 99999ull, true};
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(got.data().participant_id, 42u);
  EXPECT_EQ(got.data().step, 99999ull);
  EXPECT_TRUE(got.data().end_run);
}

TEST(DdsRoundTrip, SimControl) {
  Pair pair;
  std::string command = "speed";
  SimControl sent{};
  sent.seq = 2;
  sent.command = BorrowString(command);
  sent.agent_id = 0;
  sent.value = 4.0;
  const auto got = RoundTrip(pair, sent);
  EXPECT_EQ(got.data().seq, 2u);
  EXPECT_EQ(ViewString(got.data().command), "speed");
  EXPECT_EQ(got.data().agent_id, 0u);
  EXPECT_EQ(got.data().value, 4.0);
}

// QoS behaviour the topics rely on (TOPICS.md).

// The topics are keyless (as ROS 2's): one history holds every agent's commands, in order.
TEST(DdsTopicQos, HeadingCommandReaderHoldsEveryAgentsCommands) {
  Pair pair;
  Writer<HeadingCommand> writer(pair.sender);
  Reader<HeadingCommand> reader(pair.receiver);
  ASSERT_TRUE(writer.WaitForSubscriptions(1, kTimeout));
  writer.Write(HeadingCommand{1, 1, 0.1, true});
  writer.Write(HeadingCommand{1, 2, 0.2, true});
  writer.Write(HeadingCommand{2, 1, 0.3, false});
  const auto samples = TakeValid(reader, 3);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].data().agent_id, 1u);
  EXPECT_EQ(samples[0].data().seq, 1u);
  EXPECT_EQ(samples[1].data().seq, 2u);
  EXPECT_EQ(samples[2].data().agent_id, 2u);
}

// The pond's tracker writer: one writer, a pose per agent per step, sized by the agent count
// (a keep-last 1 keyless writer or reader would keep one pose of all).
TEST(DdsTopicQos, OneWriterOfManyAgentsLosesNoPose) {
  constexpr uint32_t kAgents = 1500;  // past kMinAgentTopicDepth: the depth follows the count
  constexpr uint32_t kSteps = 2;
  Pair pair;
  Writer<TrackerPose> writer(pair.sender, qos::TrackerPose(kAgents));
  Reader<TrackerPose> reader(pair.receiver, qos::TrackerPose(kAgents));
  ASSERT_TRUE(writer.WaitForSubscriptions(1, kTimeout));
  for (uint32_t step = 1; step <= kSteps; ++step)
    for (uint32_t id = 0; id < kAgents; ++id)
      writer.Write(TrackerPose{id, step, 0.1 * step, 1, 2, 3});
  std::vector<Sample<TrackerPose>> got;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  while (got.size() < kAgents * kSteps && std::chrono::steady_clock::now() < deadline) {
    reader.WaitForData(100ms);
    for (auto& s : reader.Take(4096))
      if (s.valid()) got.push_back(std::move(s));
  }
  ASSERT_EQ(got.size(), kAgents * kSteps);
  for (std::size_t k = 0; k < got.size(); ++k) {  // one writer: in the order written
    EXPECT_EQ(got[k].data().agent_id, k % kAgents);
    EXPECT_EQ(got[k].data().seq, k / kAgents + 1);
  }
  EXPECT_EQ(qos::AgentTopicDepth(1), qos::kMinAgentTopicDepth);
  EXPECT_EQ(qos::AgentTopicDepth(kAgents),
            static_cast<int32_t>(kAgents) * qos::kSamplesInFlightPerAgent);
}

// Each agent writes its samples through its own writer, and a transient-local writer replays
// its last kSampleReplayDepth (the topic is keyless: per writer, so per agent).
TEST(DdsTopicQos, LateMapperGetsEveryPollutionSample) {
  constexpr uint32_t kAgents = 4, kPerAgent = 50;  // 50 < kSampleReplayDepth
  Pair pair;
  std::vector<Writer<PollutionSample>> writers;
  for (uint32_t id = 0; id < kAgents; ++id) writers.emplace_back(pair.sender);
  for (uint32_t seq = 0; seq < kAgents * kPerAgent; ++seq) {
    writers[seq % kAgents].Write(PollutionSample{seq % kAgents, seq, seq * 0.5, seq * 0.01});
  }
  Reader<PollutionSample> late(pair.receiver);  // joins after all were written
  const auto samples = TakeValid(late, kAgents * kPerAgent);
  ASSERT_EQ(samples.size(), kAgents * kPerAgent);
  std::vector<bool> seen(kAgents * kPerAgent, false);
  for (const auto& s : samples) seen.at(s.data().seq) = true;
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](bool b) { return b; }));
}

TEST(DdsTopicQos, LateUiGetsTheLastMissionStatus) {
  Pair pair;
  Writer<MissionStatus> writer(pair.sender);
  std::string phase;
  std::string reason;
  for (int i = 0; i < 3; ++i) {
    phase = "phase-" + std::to_string(i);
    MissionStatus status{};
    status.time_s = i;
    status.phase = BorrowString(phase);
    status.end_reason = BorrowString(reason);
    writer.Write(status);
  }
  Reader<MissionStatus> late(pair.receiver);
  const auto samples = TakeValid(late, 1);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(ViewString(samples[0].data().phase), "phase-2");
  EXPECT_TRUE(late.Take().empty());  // keep-last 1: nothing older
}

template <TopicType T>
bool WriterOffersOnlyXcdr1(const Participant& participant) {
  Writer<T> writer(participant);
  dds_qos_t* qos = dds_create_qos();
  uint32_t n = 0;
  dds_data_representation_id_t* values = nullptr;
  const bool ok = dds_get_qos(writer.handle(), qos) == DDS_RETCODE_OK &&
                  dds_qget_data_representation(qos, &n, &values) && n == 1 &&
                  values[0] == DDS_DATA_REPRESENTATION_XCDR1;
  dds_free(values);
  dds_delete_qos(qos);
  return ok;
}

TEST(DdsTopicQos, EveryWriterOffersOnlyXcdr1) {
  TestDomain domain;
  Participant participant(domain.id());
  auto check = [&](auto type) {
    using T = decltype(type);
    EXPECT_TRUE(WriterOffersOnlyXcdr1<T>(participant)) << TopicTraits<T>::kTopicName;
  };
  std::apply([&](auto... type) { (check(type), ...); }, AllTopicTypes{});
}

TEST(DdsTopicQos, TypeNamesAreRos2Names) {
  EXPECT_STREQ(TopicTraits<AgentTelemetry>::Descriptor()->m_typename,
               "swarm_msgs::msg::dds_::AgentTelemetry_");
  EXPECT_STREQ(TopicTraits<Frame>::Descriptor()->m_typename, "swarm_msgs::msg::dds_::Frame_");
  auto check = [](auto type) {
    const std::string name = TopicTraits<decltype(type)>::kTopicName;
    EXPECT_EQ(name.rfind("rt/swarm/", 0), 0u) << name;
  };
  std::apply([&](auto... type) { (check(type), ...); }, AllTopicTypes{});
}

// rmw_cyclonedds' readers are keyless, and Cyclone matches a keyed writer only with a keyed
// reader (idl/TOPICS.md, "Keys"): no type of the swarm may have a key.
TEST(DdsTopicQos, EveryTypeIsKeyless) {
  auto check = [](auto type) {
    using T = decltype(type);
    EXPECT_EQ(TopicTraits<T>::Descriptor()->m_nkeys, 0u) << TopicTraits<T>::kTopicName;
  };
  std::apply([&](auto... type) { (check(type), ...); }, AllTopicTypes{});
}

}  // namespace
}  // namespace swima::dds
