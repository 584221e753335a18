// Damaged files: each one is refused with a ReadError naming the byte offset of the damage
// (truncations, wrong magic, CRC mismatches, oversize lengths); none crashes or hangs.
#include <string>

#include "gtest/gtest.h"
#include "mcap/reader.h"
#include "tests/mcap/mcap_test_files.h"

namespace swima::mcap {
namespace {

WriterOptions Options(Compression c, uint64_t chunk_bytes = 1024) {
  WriterOptions o;
  o.profile = "ros2";
  o.compression = c;
  o.chunk_size_bytes = chunk_bytes;
  return o;
}

// The ReadError `bytes` gives; fails the test if it reads.
ReadError ErrorOf(std::vector<uint8_t> bytes) {
  try {
    Reader r(std::move(bytes));
  } catch (const ReadError& e) {
    return e;
  }
  ADD_FAILURE() << "a damaged file was read without an error";
  return ReadError(~uint64_t{0}, "none");
}

void PutU64(std::vector<uint8_t>& b, uint64_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<uint8_t>(v >> (8 * i));
}

TEST(DamagedFile, WrongMagicAtOffsetZero) {
  std::vector<uint8_t> b = test::WriteSampleFile(Options(Compression::kZstd), 50);
  b[1] = 'X';
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), 0u);
  EXPECT_NE(std::string(e.what()).find("wrong magic"), std::string::npos) << e.what();
  EXPECT_EQ(ErrorOf({}).offset(), 0u);
  EXPECT_EQ(ErrorOf({0x89, 'M'}).offset(), 0u);
}

// Cut at every byte: always an error, at an offset inside the cut file, never a crash.
TEST(DamagedFile, TruncatedAtEveryByte) {
  for (Compression c : {Compression::kZstd, Compression::kNone}) {
    const std::vector<uint8_t> whole = test::WriteSampleFile(Options(c, 256), 40);
    for (std::size_t size = 0; size < whole.size(); ++size) {
      const ReadError e = ErrorOf(std::vector<uint8_t>(whole.begin(), whole.begin() + size));
      EXPECT_LE(e.offset(), size) << "cut at " << size << ": " << e.what();
    }
  }
}

// A file cut inside a chunk names that chunk's record.
TEST(DamagedFile, CutMidChunkNamesTheChunk) {
  const std::vector<uint8_t> whole = test::WriteSampleFile(Options(Compression::kZstd), 400);
  const ChunkIndex second = Reader(whole).chunk_indexes().at(1);
  std::vector<uint8_t> cut(whole.begin(), whole.begin() + second.chunk_start_offset + 40);
  const ReadError e = ErrorOf(cut);
  EXPECT_EQ(e.offset(), second.chunk_start_offset) << e.what();
  EXPECT_NE(std::string(e.what()).find("Chunk record length"), std::string::npos) << e.what();
}

// Every single byte flipped: every byte of the file is under a CRC, a length or a magic.
TEST(DamagedFile, EveryFlippedByteIsRefused) {
  for (Compression c : {Compression::kZstd, Compression::kNone}) {
    const std::vector<uint8_t> whole = test::WriteSampleFile(Options(c, 256), 30);
    for (std::size_t at = 0; at < whole.size(); ++at) {
      std::vector<uint8_t> b = whole;
      b[at] ^= 0x5A;
      const ReadError e = ErrorOf(b);
      EXPECT_LE(e.offset(), whole.size()) << "flip at " << at;
    }
  }
}

TEST(DamagedFile, ChunkCrcMismatchNamesTheChunk) {
  const std::vector<uint8_t> whole = test::WriteSampleFile(Options(Compression::kNone), 200);
  const ChunkIndex first = Reader(whole).chunk_indexes().at(0);
  std::vector<uint8_t> b = whole;
  b[first.chunk_start_offset + first.chunk_length - 3] ^= 0x01;  // inside a message's payload
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), first.chunk_start_offset);
  EXPECT_NE(std::string(e.what()).find("chunk CRC mismatch"), std::string::npos) << e.what();
}

TEST(DamagedFile, SummaryCrcMismatch) {
  std::vector<uint8_t> b = test::WriteSampleFile(Options(Compression::kZstd), 200);
  const Reader good(b);
  b[good.footer().summary_start + 20] ^= 0x01;  // inside the first summary Schema record
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), b.size() - 8 - 29 + 9 + 16);  // the footer's summary_crc field
  EXPECT_NE(std::string(e.what()).find("summary CRC mismatch"), std::string::npos) << e.what();
}

TEST(DamagedFile, DataSectionCrcMismatchNamesDataEnd) {
  std::vector<uint8_t> b = test::WriteSampleFile(Options(Compression::kZstd), 200);
  const uint64_t data_end = Reader(b).footer().summary_start - 13;
  b[8 + 9 + 4 + 1] ^= 0x01;  // the Header's profile string: "ros2" -> "rps2"
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), data_end);
  EXPECT_NE(std::string(e.what()).find("data section CRC mismatch"), std::string::npos) << e.what();
}

TEST(DamagedFile, OversizeRecordLength) {
  std::vector<uint8_t> b = test::WriteSampleFile(Options(Compression::kZstd), 200);
  const uint64_t chunk = Reader(b).chunk_indexes().at(0).chunk_start_offset;
  PutU64(b, chunk + 1, uint64_t{1} << 62);
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), chunk);
  EXPECT_NE(std::string(e.what()).find("runs past"), std::string::npos) << e.what();
}

TEST(DamagedFile, OversizeStringLengthNamesTheField) {
  std::vector<uint8_t> b = test::WriteSampleFile(Options(Compression::kZstd), 10);
  b[8 + 9] = 0xFF;  // the Header's profile length
  b[8 + 9 + 3] = 0x7F;
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), 8u + 9u);
  EXPECT_NE(std::string(e.what()).find("string length"), std::string::npos) << e.what();
}

TEST(DamagedFile, OversizeUncompressedSizeIsRefusedBeforeAllocating) {
  std::vector<uint8_t> b = test::WriteSampleFile(Options(Compression::kZstd), 200);
  const uint64_t chunk = Reader(b).chunk_indexes().at(0).chunk_start_offset;
  PutU64(b, chunk + 9 + 16, uint64_t{1} << 50);  // uncompressed_size
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), chunk);
  EXPECT_NE(std::string(e.what()).find("over the reader's limit"), std::string::npos) << e.what();
}

TEST(DamagedFile, MissingClosingMagicIsReportedAtTheEnd) {
  std::vector<uint8_t> b = test::WriteSampleFile(Options(Compression::kZstd), 20);
  b.resize(b.size() - 1);
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), b.size());
  EXPECT_NE(std::string(e.what()).find("closing MCAP magic"), std::string::npos) << e.what();
}

// A Metadata Index that points next to its record, or a Metadata record cut open, names the
// offset; with the summary CRC off (0) the index itself is what the reader checks.
TEST(DamagedFile, MetadataIndexMustPointAtItsRecord) {
  WriterOptions o = Options(Compression::kZstd);
  const std::vector<Metadata> meta = {{"swarm_mission", {{"seed", "7"}}}};
  std::vector<uint8_t> b = test::WriteSampleFile(o, 100, meta);
  const Reader good(b);
  const uint64_t record = good.metadata().at(0).file_offset;
  // the summary's copy of the offset: find it, point it one byte on, and clear the summary CRC
  uint64_t index_at = 0;
  for (uint64_t at = good.footer().summary_start; at + 8 <= b.size(); ++at) {
    uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = v << 8 | b[at + i];
    if (v == record && b[at - 9] == static_cast<uint8_t>(Opcode::kMetadataIndex)) index_at = at;
  }
  ASSERT_NE(index_at, 0u);
  PutU64(b, index_at, record + 1);
  for (uint64_t i = 0; i < 4; ++i) b[b.size() - 8 - 29 + 9 + 16 + i] = 0;  // summary_crc: none
  const ReadError e = ErrorOf(b);
  EXPECT_EQ(e.offset(), record + 1) << e.what();
  EXPECT_NE(std::string(e.what()).find("MetadataIndex \"swarm_mission\""), std::string::npos)
      << e.what();

  std::vector<uint8_t> cut = test::WriteSampleFile(o, 100, meta);
  PutU64(cut, record + 1, 3);  // the record's length: its name string runs past it
  const ReadError e2 = ErrorOf(cut);
  EXPECT_EQ(e2.offset(), record + 9) << e2.what();
  EXPECT_NE(std::string(e2.what()).find("Metadata record"), std::string::npos) << e2.what();
}

}  // namespace
}  // namespace swima::mcap
