// The MCAP records this library writes and reads (MCAP specification, "Records"). Plain values:
// strings, byte vectors and integers; every integer is little-endian in the file.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace swima::mcap {

// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': the first and the last 8 bytes of every file.
inline constexpr unsigned char kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
inline constexpr uint64_t kMagicSize = sizeof(kMagic);
// A record is <opcode u8><content length u64><content>.
inline constexpr uint64_t kRecordPrefixSize = 9;
// Footer content: summary_start u64, summary_offset_start u64, summary_crc u32.
inline constexpr uint64_t kFooterContentSize = 20;
inline constexpr uint64_t kFooterRecordSize = kRecordPrefixSize + kFooterContentSize;

enum class Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// "Chunk", "Footer", ...; "opcode 0x91" for one this library does not know.
std::string OpcodeName(uint8_t opcode);

// Nanoseconds since an epoch the file's user knows (here: the start of the simulation).
using Timestamp = uint64_t;

struct Header {
  std::string profile;  // "ros2", "", ...
  std::string library;
};

struct Schema {
  uint16_t id = 0;  // never 0
  std::string name;
  std::string encoding;  // "ros2msg", ...
  std::string data;
  bool operator==(const Schema&) const = default;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;  // 0: no schema
  std::string topic;
  std::string message_encoding;  // "cdr", ...
  std::map<std::string, std::string> metadata;
  bool operator==(const Channel&) const = default;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  Timestamp log_time = 0;
  Timestamp publish_time = 0;
  std::vector<uint8_t> data;
  uint64_t file_offset = 0;  // read: of the Message record, or of the Chunk record holding it
};

// A Metadata record: named key-value pairs about the whole file (the recorder's "swarm_mission":
// the mission file's text, the seed, ...). In the data section, outside any chunk.
struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
  uint64_t file_offset = 0;  // read: of the Metadata record
};

// The summary's pointer to a Metadata record.
struct MetadataIndex {
  uint64_t offset = 0;  // of the Metadata record, from the start of the file
  uint64_t length = 0;  // of the whole record, opcode and length included
  std::string name;
};

struct ChunkIndex {
  Timestamp message_start_time = 0;
  Timestamp message_end_time = 0;
  uint64_t chunk_start_offset = 0;  // of the Chunk record, from the start of the file
  uint64_t chunk_length = 0;        // of the whole record, opcode and length included
  std::map<uint16_t, uint64_t> message_index_offsets;  // channel -> its Message Index record
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  Timestamp message_start_time = 0;
  Timestamp message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

struct SummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

struct Footer {
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};

}  // namespace swima::mcap
