// Files written by Writer read back by Reader, and their layout checked byte by byte against
// the MCAP specification: magic, Header, chunks, Data End CRC, summary, Footer.
#include <cstring>

#include "gtest/gtest.h"
#include "mcap/crc32.h"
#include "mcap/reader.h"
#include "tests/mcap/mcap_test_files.h"

namespace swima::mcap {
namespace {

uint64_t U64At(const std::vector<uint8_t>& b, uint64_t at) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | b[at + i];
  return v;
}
uint32_t U32At(const std::vector<uint8_t>& b, uint64_t at) {
  return static_cast<uint32_t>(U64At(b, at) & 0xFFFFFFFFu);
}

WriterOptions Options(Compression c, uint64_t chunk_bytes) {
  WriterOptions o;
  o.profile = "ros2";
  o.compression = c;
  o.chunk_size_bytes = chunk_bytes;
  return o;
}

void ExpectSampleFileReadsBack(const Reader& r, int n) {
  EXPECT_EQ(r.header().profile, "ros2");
  EXPECT_EQ(r.header().library, "swima_mcap");
  ASSERT_EQ(r.schemas().size(), 2u);
  EXPECT_EQ(r.schemas().at(1).name, "pkg/msg/Pose");
  EXPECT_EQ(r.schemas().at(2).data, "string data\n");
  ASSERT_EQ(r.channels().size(), 3u);
  EXPECT_EQ(r.channels().at(1).metadata.at("offered_qos_profiles"), "- depth: 1");
  EXPECT_EQ(r.channels().at(3).topic, "/c");
  EXPECT_EQ(r.channels().at(3).schema_id, 2);
  EXPECT_EQ(r.channels().at(3).metadata.size(), 2u);
  ASSERT_EQ(r.messages().size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Message& m = r.messages()[i];
    EXPECT_EQ(m.channel_id, i % 5 == 4 ? 3 : (i % 2 ? 2 : 1)) << i;
    EXPECT_EQ(m.sequence, static_cast<uint32_t>(i));
    EXPECT_EQ(m.log_time, 1000u * static_cast<uint64_t>(i));
    EXPECT_EQ(m.publish_time, m.log_time + 1);
    EXPECT_EQ(m.data, test::SamplePayload(i)) << i;
  }
  EXPECT_TRUE(r.has_summary());
  EXPECT_EQ(r.statistics().message_count, static_cast<uint64_t>(n));
  EXPECT_EQ(r.statistics().channel_count, 3u);
  EXPECT_EQ(r.statistics().schema_count, 2u);
  EXPECT_EQ(r.statistics().message_end_time, 1000u * static_cast<uint64_t>(n - 1));
  EXPECT_EQ(r.statistics().chunk_count, r.chunk_indexes().size());
}

TEST(RoundTrip, ZstdManyChunks) {
  const int n = 2000;
  const Reader r(test::WriteSampleFile(Options(Compression::kZstd, 4096), n));
  ExpectSampleFileReadsBack(r, n);
  EXPECT_GT(r.chunk_indexes().size(), 5u);
  EXPECT_EQ(r.chunk_indexes()[0].compression, "zstd");
  EXPECT_LT(r.chunk_indexes()[0].compressed_size, r.chunk_indexes()[0].uncompressed_size);
}

TEST(RoundTrip, UncompressedOneChunk) {
  const Reader r(test::WriteSampleFile(Options(Compression::kNone, 1 << 20), 300));
  ExpectSampleFileReadsBack(r, 300);
  ASSERT_EQ(r.chunk_indexes().size(), 1u);
  EXPECT_EQ(r.chunk_indexes()[0].compression, "");
}

TEST(RoundTrip, EmptyFileHasSchemasChannelsAndNoMessages) {
  const Reader r(test::WriteSampleFile(Options(Compression::kZstd, 4096), 0));
  EXPECT_EQ(r.channels().size(), 3u);
  EXPECT_TRUE(r.messages().empty());
  EXPECT_EQ(r.statistics().message_count, 0u);
}

// Metadata records (the recorder's "swarm_mission") between chunks, found by name, each with
// a Metadata Index in the summary and counted in the statistics.
TEST(RoundTrip, MetadataReadsBackWithItsIndexes) {
  const std::vector<Metadata> written = {
      {"swarm_mission", {{"mission_yaml", "name: pond\nagents:\n  count: 3\n"}, {"seed", "7"}}},
      {"empty", {}}};
  const Reader r(test::WriteSampleFile(Options(Compression::kZstd, 2048), 600, written));
  ExpectSampleFileReadsBack(r, 600);
  ASSERT_EQ(r.metadata().size(), 4u);
  EXPECT_EQ(r.metadata()[0].name, "swarm_mission");
  EXPECT_EQ(r.metadata()[1].name, "empty");
  EXPECT_EQ(r.metadata()[2].name, "swarm_mission.again");
  EXPECT_EQ(r.metadata()[0].metadata, written[0].metadata);
  EXPECT_TRUE(r.metadata()[1].metadata.empty());
  const Metadata* found = r.FindMetadata("swarm_mission");
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->metadata.at("seed"), "7");
  EXPECT_EQ(r.FindMetadata("nothing"), nullptr);
  // the halfway records sit between chunks, after the first chunk
  EXPECT_GT(r.metadata()[2].file_offset, r.chunk_indexes().at(0).chunk_start_offset);
  ASSERT_EQ(r.metadata_indexes().size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.metadata_indexes()[i].offset, r.metadata()[i].file_offset);
    EXPECT_EQ(r.metadata_indexes()[i].name, r.metadata()[i].name);
  }
  EXPECT_EQ(r.statistics().metadata_count, 4u);
  EXPECT_EQ(r.MessagesInRange(0, 1'000'000).size(), 600u);  // the seek skips them
}

// A seeking reader finds exactly the messages of a time window through the indexes.
TEST(RoundTrip, MessagesInRangeThroughTheIndexes) {
  const Reader r(test::WriteSampleFile(Options(Compression::kZstd, 2048), 1500));
  const Timestamp start = 333'500, end = 901'000;
  std::vector<const Message*> expected;
  for (const Message& m : r.messages())
    if (m.log_time >= start && m.log_time <= end) expected.push_back(&m);
  EXPECT_EQ(r.MessagesInRange(start, end), expected);
  EXPECT_EQ(expected.size(), 901u - 334u + 1u);
  EXPECT_TRUE(r.MessagesInRange(10'000'000, 20'000'000).empty());
}

// The layout, checked without the Reader: magic at both ends, the Header first, Footer offsets,
// the Data End CRC over every byte before it and the summary CRC over the summary.
TEST(RoundTrip, LayoutAndCrcsFollowTheSpecification) {
  const std::vector<uint8_t> b = test::WriteSampleFile(Options(Compression::kZstd, 4096), 500);
  ASSERT_GT(b.size(), 100u);
  EXPECT_EQ(std::memcmp(b.data(), kMagic, 8), 0);
  EXPECT_EQ(std::memcmp(b.data() + b.size() - 8, kMagic, 8), 0);
  EXPECT_EQ(b[8], 0x01);  // Header
  const uint64_t footer = b.size() - 8 - 29;
  ASSERT_EQ(b[footer], 0x02);
  EXPECT_EQ(U64At(b, footer + 1), 20u);
  const uint64_t summary_start = U64At(b, footer + 9);
  const uint64_t summary_offset_start = U64At(b, footer + 17);
  const uint32_t summary_crc = U32At(b, footer + 25);
  // Data End (13 bytes) just before the summary, with the CRC of everything before it.
  const uint64_t data_end = summary_start - 13;
  ASSERT_EQ(b[data_end], 0x0F);
  EXPECT_EQ(U64At(b, data_end + 1), 4u);
  EXPECT_EQ(U32At(b, data_end + 9), ComputeCrc32(b.data(), data_end));
  EXPECT_EQ(summary_crc, ComputeCrc32(b.data() + summary_start, footer + 25 - summary_start));
  // The summary starts with the Schema group; Summary Offset records follow it.
  EXPECT_EQ(b[summary_start], 0x03);
  EXPECT_EQ(b[summary_offset_start], 0x0E);
  // The first chunk follows the Header, and a Message Index follows it.
  const uint64_t chunk = 8 + 9 + U64At(b, 9);
  ASSERT_EQ(b[chunk], 0x06);
  EXPECT_EQ(b[chunk + 9 + U64At(b, chunk + 1)], 0x07);
  const Reader r(b);
  EXPECT_EQ(r.chunk_indexes().at(0).chunk_start_offset, chunk);
}

}  // namespace
}  // namespace swima::mcap
