// The RAII layer: errors become swima::dds::Error, entities move, destructors never throw.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <utility>

#include "dds/error.h"
#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/writer.h"
#include "tests/dds/test_domain.h"

namespace swima::dds {
namespace {

using testing::TestDomain;

bool IsLiveEntity(dds_entity_t handle) {
  dds_domainid_t domain = 0;
  return dds_get_domainid(handle, &domain) == DDS_RETCODE_OK;
}

TEST(DdsError, BadDomainIdThrowsErrorNamingTheCallAndCode) {
  // Domain ids above 232 have no valid port numbers.
  try {
    Participant participant(300);
    FAIL() << "a participant on domain 300 was created";
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.call(), "dds_create_participant");
    EXPECT_LT(error.code(), 0);
    EXPECT_NE(what.find("dds_create_participant failed: "), std::string::npos) << what;
    EXPECT_NE(what.find(dds_strretcode(error.code())), std::string::npos) << what;
    EXPECT_NE(what.find("dds/participant.cpp:"), std::string::npos) << what;
  }
}

TEST(DdsError, CheckPassesNonNegativeValues) {
  EXPECT_EQ(Check(0, "x"), 0);
  EXPECT_EQ(Check(42, "x"), 42);
  EXPECT_THROW(Check(DDS_RETCODE_TIMEOUT, "dds_x"), Error);
}

TEST(DdsError, ErrorNamesTheCallersLocation) {
  try {
    Check(DDS_RETCODE_BAD_PARAMETER, "dds_pretend");
    FAIL();
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("dds_pretend failed: Bad Parameter (-3)"), std::string::npos) << what;
    EXPECT_NE(what.find("dds/raii_test.cpp:"), std::string::npos) << what;
  }
}

TEST(DdsRaii, ParticipantHasGuidAndInstanceHandle) {
  TestDomain domain;
  Participant a(domain.id(), "raii-a");
  Participant b(domain.id());
  EXPECT_EQ(a.domain_id(), domain.id());
  EXPECT_NE(a.guid(), b.guid());
  EXPECT_FALSE(a.guid().SameParticipant(b.guid()));
  EXPECT_NE(a.InstanceHandle(), 0u);
  EXPECT_NE(a.InstanceHandle(), b.InstanceHandle());
  EXPECT_EQ(a.guid().ToString().size(), 35u);
}

TEST(DdsRaii, MoveConstructionTransfersTheHandle) {
  TestDomain domain;
  Participant a(domain.id());
  const dds_entity_t handle = a.handle();
  Participant b(std::move(a));
  EXPECT_EQ(a.handle(), 0);  // NOLINT(bugprone-use-after-move): checking the moved-from state
  EXPECT_FALSE(a);
  EXPECT_EQ(b.handle(), handle);
  EXPECT_TRUE(IsLiveEntity(handle));
}

TEST(DdsRaii, MoveAssignmentDeletesTheOldEntity) {
  TestDomain domain;
  Participant a(domain.id());
  Participant b(domain.id());
  const dds_entity_t old_b = b.handle();
  const dds_entity_t kept = a.handle();
  b = std::move(a);
  EXPECT_FALSE(IsLiveEntity(old_b));
  EXPECT_TRUE(IsLiveEntity(kept));
  EXPECT_EQ(b.handle(), kept);
}

TEST(DdsRaii, DestructorDeletesTheEntity) {
  TestDomain domain;
  dds_entity_t handle = 0;
  {
    Participant participant(domain.id());
    handle = participant.handle();
    EXPECT_TRUE(IsLiveEntity(handle));
  }
  EXPECT_FALSE(IsLiveEntity(handle));
}

TEST(DdsRaii, WriterAndReaderMove) {
  TestDomain domain;
  Participant participant(domain.id());
  Writer<AgentTelemetry> writer(participant);
  Reader<AgentTelemetry> reader(participant);
  const dds_entity_t writer_handle = writer.handle();
  Writer<AgentTelemetry> moved_writer(std::move(writer));
  Reader<AgentTelemetry> moved_reader(std::move(reader));
  EXPECT_EQ(moved_writer.handle(), writer_handle);
  EXPECT_EQ(writer.handle(), 0);  // NOLINT(bugprone-use-after-move)
  ASSERT_TRUE(moved_reader.WaitForPublications(1, std::chrono::seconds(10)));
  AgentTelemetry sample{};
  sample.agent_id = 3;
  moved_writer.Write(sample);
  ASSERT_TRUE(moved_reader.WaitForData(std::chrono::seconds(10)));
  auto samples = moved_reader.Take();
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].data().agent_id, 3u);
}

TEST(DdsRaii, WriterMoveAssignmentDeletesTheOldWriterAndTopic) {
  TestDomain domain;
  Participant participant(domain.id());
  Writer<SimControl> a(participant);
  Writer<SimControl> b(participant);
  const dds_entity_t old_writer = b.handle();
  const dds_entity_t old_topic = dds_get_topic(old_writer);
  ASSERT_GT(old_topic, 0);
  b = std::move(a);
  EXPECT_FALSE(IsLiveEntity(old_writer));
  EXPECT_FALSE(IsLiveEntity(old_topic));
  EXPECT_TRUE(IsLiveEntity(b.handle()));
  EXPECT_TRUE(IsLiveEntity(dds_get_topic(b.handle())));
}

TEST(DdsRaii, ReaderMoveAssignmentDeletesTheOldReaderAndTopic) {
  TestDomain domain;
  Participant participant(domain.id());
  Reader<SimControl> a(participant);
  Reader<SimControl> b(participant);
  const dds_entity_t old_reader = b.handle();
  const dds_entity_t old_topic = dds_get_topic(old_reader);
  ASSERT_GT(old_topic, 0);
  b = std::move(a);
  EXPECT_FALSE(IsLiveEntity(old_reader));
  EXPECT_FALSE(IsLiveEntity(old_topic));
  EXPECT_TRUE(IsLiveEntity(b.handle()));
}

TEST(DdsRaii, DeletingTheParticipantFirstLeavesChildrenHarmless) {
  TestDomain domain;
  std::optional<Participant> participant(std::in_place, domain.id());
  Writer<HeadingCommand> writer(*participant);
  const dds_entity_t writer_handle = writer.handle();
  participant.reset();  // Cyclone deletes the writer and topic with their participant
  EXPECT_FALSE(IsLiveEntity(writer_handle));
  HeadingCommand command{};
  try {
    writer.Write(command);
    FAIL() << "write on a deleted writer succeeded";
  } catch (const Error& error) {
    EXPECT_EQ(error.call(), "dds_write");
  }
  // ~Writer runs here and must neither throw nor crash.
}

TEST(DdsRaii, MovedFromWriterThrowsOnUse) {
  TestDomain domain;
  Participant participant(domain.id());
  Writer<Clock> writer(participant);
  Writer<Clock> other(std::move(writer));
  Clock tick{};
  EXPECT_THROW(writer.Write(tick), Error);  // NOLINT(bugprone-use-after-move)
  EXPECT_NO_THROW(other.Write(tick));
}

TEST(DdsRaii, ReaderOnDeletedParticipantThrowsOnTake) {
  TestDomain domain;
  std::optional<Participant> participant(std::in_place, domain.id());
  Reader<Frame> reader(*participant);
  participant.reset();
  EXPECT_THROW(reader.Take(), Error);
  EXPECT_THROW(reader.MatchedPublications(), Error);
}

}  // namespace
}  // namespace swima::dds
