// RawWriter: the CDR bytes a RawReader took, written again, arrive as the same bytes (a replay
// sends exactly what was recorded), also for a type with strings; bytes that are not a sample
// of the topic's type are refused before anything is written.
#include "dds/raw_writer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>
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

// Samples written by Writer<T> and taken as bytes, then written by a RawWriter and taken again.
template <TopicType T>
void ExpectSameBytesAfterRawWrite(const std::vector<T>& sent) {
  TestDomain domain;
  Participant source(domain.id(), "source");
  Participant player(domain.id(), "player");
  Participant receiver(domain.id(), "receiver");
  const Qos keep_all = TopicTraits<T>::DefaultQos().KeepAll();
  RawReader recorded = RawReader::For<T>(receiver, keep_all);
  std::vector<RawSample> first;
  {
    Writer<T> writer(source);
    ASSERT_TRUE(writer.WaitForSubscriptions(1, 10s));
    for (const T& s : sent) writer.Write(s);
    first = TakeRaw(recorded, sent.size());
  }
  ASSERT_EQ(first.size(), sent.size());
  RawWriter raw = RawWriter::For<T>(player);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (raw.MatchedSubscriptions() < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(10ms);
  ASSERT_EQ(raw.MatchedSubscriptions(), 1u);
  for (const RawSample& s : first) raw.Write(s.cdr);
  const std::vector<RawSample> again = TakeRaw(recorded, sent.size());
  ASSERT_EQ(again.size(), sent.size());
  // one writer on a keyless topic: a take returns the samples in the order written
  const auto bytes = [](const std::vector<RawSample>& v) {
    std::vector<std::string> out;
    for (const RawSample& s : v) out.emplace_back(s.cdr.begin(), s.cdr.end());
    return out;
  };
  EXPECT_EQ(bytes(again), bytes(first));
}

TEST(RawWriter, FixedSizeSamplesArriveAsTheSameBytes) {
  ExpectSameBytesAfterRawWrite<TrackerPose>(
      {{3, 7, 1.5, -0.25, 2.0, 3.1}, {4, 8, 1.6, 0.5, 1e-3, -2.0}});
}

TEST(RawWriter, SamplesWithStringsArriveAsTheSameBytes) {
  std::string phase = "surveying", reason = "";
  MissionStatus s{};
  s.time_s = 12.5;
  s.phase = phase.data();
  s.coverage_fraction = 0.25;
  s.agents_alive = 3;
  s.agents_total = 4;
  s.end_reason = reason.data();
  ExpectSameBytesAfterRawWrite<MissionStatus>({s});
}

TEST(RawWriter, RefusesBytesThatAreNotASample) {
  TestDomain domain;
  Participant p(domain.id(), "player");
  RawWriter raw = RawWriter::For<TrackerPose>(p);
  const std::vector<uint8_t> cut = {0x00, 0x01, 0x00, 0x00, 1, 0, 0, 0};  // 4 of 40 bytes
  EXPECT_THROW(raw.Write(cut), std::invalid_argument);
  EXPECT_THROW(raw.Check(cut), std::invalid_argument);
  const std::vector<uint8_t> xcdr2(44, 0x07);  // encapsulation 0x0707: not XCDR1
  EXPECT_THROW(raw.Check(xcdr2), std::invalid_argument);
  EXPECT_THROW(raw.Check(std::vector<uint8_t>{0x00}), std::invalid_argument);
  std::vector<uint8_t> good(44, 0);
  good[1] = 0x01;
  EXPECT_NO_THROW(raw.Check(good));
  std::vector<uint8_t> big_endian(44, 0);  // CDR_BE: swapped to host order, still a sample
  EXPECT_NO_THROW(raw.Check(big_endian));
}

}  // namespace
}  // namespace swima::dds
