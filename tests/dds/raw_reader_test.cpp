// RawReader: the serialized bytes of a sample, from another participant and from the same one,
// are the CDR encapsulation header (XCDR1 little-endian) and the fields in XCDR1 layout.
#include "dds/raw_reader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include "dds/participant.h"
#include "dds/writer.h"
#include "tests/dds/take_raw.h"
#include "tests/dds/test_domain.h"

namespace swima::dds {
namespace {

using namespace std::chrono_literals;
using testing::TakeRaw;
using testing::TestDomain;

template <typename V>
V At(const std::vector<uint8_t>& b, std::size_t at) {
  V v;
  std::memcpy(&v, b.data() + at, sizeof v);  // little-endian host and wire (checked below)
  return v;
}

// XCDR1 of TrackerPose: header, agent_id u32 @4, seq u32 @8, stamp_s f64 @12 (8-aligned from the
// payload start: offset 8 of the payload, 12 of the buffer), x_m @20, y_m @28, psi_rad @36.
void ExpectPose(const RawSample& s, const TrackerPose& p) {
  ASSERT_EQ(s.cdr.size(), 4u + 40u);
  EXPECT_EQ(s.cdr[0], 0x00);
  EXPECT_EQ(s.cdr[1], 0x01);  // CDR_LE
  EXPECT_EQ(At<uint32_t>(s.cdr, 4), p.agent_id);
  EXPECT_EQ(At<uint32_t>(s.cdr, 8), p.seq);
  EXPECT_EQ(At<double>(s.cdr, 12), p.stamp_s);
  EXPECT_EQ(At<double>(s.cdr, 20), p.x_m);
  EXPECT_EQ(At<double>(s.cdr, 28), p.y_m);
  EXPECT_EQ(At<double>(s.cdr, 36), p.psi_rad);
  EXPECT_TRUE(s.info.valid_data);
}

TEST(RawReader, RemoteAndLocalSamplesAreTheirCdrBytes) {
  TestDomain domain;
  Participant sender(domain.id(), "sender");
  Participant receiver(domain.id(), "receiver");
  const Qos qos = TopicTraits<TrackerPose>::DefaultQos().KeepAll();
  RawReader remote = RawReader::For<TrackerPose>(receiver, qos);
  RawReader local = RawReader::For<TrackerPose>(sender, qos);
  Writer<TrackerPose> writer(sender);
  ASSERT_TRUE(writer.WaitForSubscriptions(2, 10s));
  EXPECT_EQ(remote.MatchedPublications(), 1u);
  const std::vector<TrackerPose> sent = {{3, 7, 1.5, -0.25, 2.0, 3.1},
                                         {4, 8, 1.6, 0.5, 1e-3, -2.0}};
  for (const TrackerPose& p : sent) writer.Write(p);
  for (RawReader* r : {&remote, &local}) {
    const std::vector<RawSample> got = TakeRaw(*r, sent.size());
    ASSERT_EQ(got.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) ExpectPose(got[i], sent[i]);
  }
  std::vector<RawSample> none;
  EXPECT_EQ(remote.Take(none), 0u);
  EXPECT_TRUE(none.empty());
  EXPECT_STREQ(remote.topic_name(), "rt/swarm/tracker_pose");
}

}  // namespace
}  // namespace swima::dds
