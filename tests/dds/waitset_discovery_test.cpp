// WaitSet, GuardCondition, matched counts, discovery listing and the project configuration.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "dds/discovery.h"
#include "dds/participant.h"
#include "dds/project_config.h"
#include "dds/reader.h"
#include "dds/waitset.h"
#include "dds/writer.h"
#include "tests/dds/test_domain.h"

namespace swima::dds {
namespace {

using namespace std::chrono_literals;
using testing::TestDomain;

TEST(DdsWaitSet, ReturnsTheTokenOfTheReaderWithData) {
  TestDomain domain;
  Participant sender(domain.id());
  Participant receiver(domain.id());
  Writer<TrackerPose> poses(sender);
  Writer<Clock> clock(sender);
  Reader<TrackerPose> pose_reader(receiver);
  Reader<Clock> clock_reader(receiver);
  WaitSet waitset;  // spans participants
  waitset.AttachData(pose_reader, 1);
  waitset.AttachData(clock_reader, 2);
  ASSERT_TRUE(clock.WaitForSubscriptions(1, 10s));
  EXPECT_TRUE(waitset.Wait(10ms).empty());  // nothing written yet
  clock.Write(Clock{1, 0.01, false, 0, 0});
  const auto fired = waitset.Wait(10s);
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0], 2);
  EXPECT_EQ(clock_reader.Take().size(), 1u);
  EXPECT_TRUE(waitset.Wait(10ms).empty());  // taken: no longer fires
}

TEST(DdsWaitSet, GuardConditionWakesAWaitingThread) {
  TestDomain domain;
  Participant participant(domain.id());
  GuardCondition stop(participant);
  WaitSet waitset(participant);
  waitset.Attach(stop, 7);
  std::thread trigger([&stop] { stop.Trigger(); });
  const auto fired = waitset.Wait(30s);
  trigger.join();
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0], 7);
  stop.Reset();
  EXPECT_TRUE(waitset.Wait(10ms).empty());
}

TEST(DdsMatching, CountsMatchedReadersAndWriters) {
  TestDomain domain;
  Participant a(domain.id());
  Participant b(domain.id());
  Participant c(domain.id());
  Writer<AgentTelemetry> writer(a);
  EXPECT_EQ(writer.MatchedSubscriptions(), 0u);
  Reader<AgentTelemetry> r1(b);
  Reader<AgentTelemetry> r2(c);
  EXPECT_TRUE(writer.WaitForSubscriptions(2, 10s));
  EXPECT_EQ(writer.MatchedSubscriptions(), 2u);
  EXPECT_TRUE(r1.WaitForPublications(1, 10s));
  EXPECT_EQ(r1.MatchedPublications(), 1u);
}

TEST(DdsMatching, WriteBatchingDeliversAfterFlush) {
  TestDomain domain;
  Participant a(domain.id());
  Participant b(domain.id());
  Writer<TrackerPose> writer(a);
  Reader<TrackerPose> reader(b);
  ASSERT_TRUE(writer.WaitForSubscriptions(1, 10s));
  SetWriteBatching(true);
  for (uint32_t id = 0; id < 20; ++id) writer.Write(TrackerPose{id, 1, 0.0, 0.0, 0.0, 0.0});
  writer.Flush();
  SetWriteBatching(false);
  std::size_t got = 0;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (got < 20 && std::chrono::steady_clock::now() < deadline) {
    reader.WaitForData(100ms);
    got += reader.Take().size();
  }
  EXPECT_EQ(got, 20u);
}

TEST(DdsDiscovery, ListsParticipantsWritersAndReaders) {
  TestDomain domain;
  Participant agent(domain.id(), "agent-3");
  Writer<AgentTelemetry> telemetry(agent);
  Reader<HeadingCommand> commands(agent);
  Participant tool(domain.id(), "swarm-topics");
  DiscoveryMonitor monitor(tool);
  DiscoverySnapshot snapshot;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  do {
    std::this_thread::sleep_for(50ms);
    snapshot = monitor.Update();
  } while ((snapshot.publications.empty() || snapshot.subscriptions.empty()) &&
           std::chrono::steady_clock::now() < deadline);

  const Guid agent_guid = agent.guid();
  const auto found = std::find_if(snapshot.participants.begin(), snapshot.participants.end(),
                                  [&](const auto& p) { return p.guid == agent_guid; });
  ASSERT_NE(found, snapshot.participants.end());
  EXPECT_EQ(found->name, "agent-3");
  ASSERT_EQ(snapshot.publications.size(), 1u);
  EXPECT_EQ(snapshot.publications[0].topic_name, "rt/swarm/agent_telemetry");
  EXPECT_EQ(snapshot.publications[0].type_name, "swarm_msgs::msg::dds_::AgentTelemetry_");
  EXPECT_TRUE(snapshot.publications[0].participant_guid == agent_guid);
  ASSERT_EQ(snapshot.subscriptions.size(), 1u);
  EXPECT_EQ(snapshot.subscriptions[0].topic_name, "rt/swarm/heading_command");

  const auto topics = SummarizeTopics(snapshot);
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(topics[0].topic_name, "rt/swarm/agent_telemetry");
  EXPECT_EQ(topics[0].writers, 1u);
  EXPECT_EQ(topics[0].readers, 0u);
  EXPECT_EQ(topics[1].topic_name, "rt/swarm/heading_command");
  EXPECT_EQ(topics[1].readers, 1u);
}

TEST(DdsDiscovery, ForgetsADeletedWriter) {
  TestDomain domain;
  Participant tool(domain.id());
  DiscoveryMonitor monitor(tool);
  {
    Participant agent(domain.id());
    Writer<StepAck> acks(agent);
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (monitor.Update().publications.empty() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(20ms);
    }
    ASSERT_EQ(monitor.Update().publications.size(), 1u);
  }
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!monitor.Update().publications.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(monitor.Update().publications.empty());
}

TEST(DdsProjectConfig, FindsTheCopyNextToTheTestBinary) {
  const auto path = ProjectConfigPath();
  EXPECT_EQ(path.filename(), "cyclonedds.xml");
  EXPECT_EQ(path.parent_path().filename(), "bin");  // tests run from build/bin
}

TEST(DdsProjectConfig, SetsTheUriOnlyWhenUnset) {
  const char* before = std::getenv("CYCLONEDDS_URI");
  const std::string saved = before != nullptr ? before : "";

  unsetenv("CYCLONEDDS_URI");
  UseProjectConfigUnlessSet();
  ASSERT_NE(std::getenv("CYCLONEDDS_URI"), nullptr);
  EXPECT_EQ(std::string(std::getenv("CYCLONEDDS_URI")), "file://" + ProjectConfigPath().string());

  setenv("CYCLONEDDS_URI", "file:///somewhere/else.xml", 1);
  UseProjectConfigUnlessSet();
  EXPECT_EQ(std::string(std::getenv("CYCLONEDDS_URI")), "file:///somewhere/else.xml");

  if (before != nullptr) {
    setenv("CYCLONEDDS_URI", saved.c_str(), 1);
  } else {
    unsetenv("CYCLONEDDS_URI");
  }
}

}  // namespace
}  // namespace swima::dds
