// Writer: an MCAP file from a stream of schemas, channels, messages and metadata. Messages go
// into chunks (zstd or uncompressed), each followed by its Message Index records; metadata goes
// between chunks. Close() writes Data End (with the data section's CRC), the summary (schemas,
// channels, statistics, metadata and chunk indexes), the Summary Offset records and the Footer
// (with the summary's CRC), so a reader can seek by time without reading the data section.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mcap/compression.h"
#include "mcap/crc32.h"
#include "mcap/records.h"

namespace swima::mcap {

struct WriterOptions {
  std::string profile;                 // the Header's profile, e.g. "ros2"
  std::string library = "swima_mcap";  // the Header's library
  Compression compression = Compression::kZstd;
  uint64_t chunk_size_bytes = 1 << 20;  // uncompressed records per chunk before it is written
  int zstd_level = 3;                   // zstd's own default level (ZSTD_CLEVEL_DEFAULT)
};

// Move-only. Throws std::runtime_error when the file cannot be opened or written, and
// std::invalid_argument for a message on a channel never added.
class Writer {
 public:
  Writer(const std::string& path, WriterOptions options);
  ~Writer();  // Close(), errors dropped: call Close() to see them
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids are given in order from 1.
  uint16_t AddSchema(const std::string& name, const std::string& encoding, const std::string& data);
  uint16_t AddChannel(uint16_t schema_id, const std::string& topic,
                      const std::string& message_encoding,
                      const std::map<std::string, std::string>& metadata);
  void Write(uint16_t channel_id, uint32_t sequence, Timestamp log_time, Timestamp publish_time,
             std::span<const uint8_t> data);
  // A Metadata record, written at once (before the open chunk, which is still in memory), and
  // its Metadata Index in the summary.
  void AddMetadata(const std::string& name, const std::map<std::string, std::string>& metadata);
  // Ends the file; idempotent.
  void Close();

  uint64_t messages_written() const noexcept { return stats_.message_count; }

 private:
  void FlushChunk();
  void WriteSummary();
  void Emit(std::span<const uint8_t> bytes);

  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::string path_;
  uint64_t offset_ = 0;  // bytes written so far
  Crc32 data_crc_;       // from the first byte to the Data End record
  Crc32 summary_crc_;    // from the summary's first byte, once it starts
  bool in_summary_ = false;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  Statistics stats_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;

  // The open chunk: its records, uncompressed, and each channel's (log_time, offset) entries.
  std::vector<uint8_t> chunk_;
  std::map<uint16_t, std::vector<std::pair<Timestamp, uint64_t>>> chunk_index_entries_;
  Timestamp chunk_start_time_ = 0, chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;
  std::vector<uint8_t> scratch_;  // compressed records and record framing
};

}  // namespace swima::mcap
