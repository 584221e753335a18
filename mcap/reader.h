// Reader: an MCAP file read whole into memory and checked before anything is returned: the
// magic at both ends, every record's length against the bytes there are, the Data End CRC,
// each chunk's size and CRC, the summary's CRC, and every index (chunk indexes, message indexes,
// metadata indexes, summary offsets, statistics) against the records it points at. A damaged file
// throws ReadError naming the byte offset of the first thing wrong; no input makes it crash or
// loop.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mcap/byte_cursor.h"
#include "mcap/records.h"

namespace swima::mcap {

struct ReaderLimits {
  uint64_t max_chunk_uncompressed_bytes = uint64_t{1} << 30;  // refuse bigger chunks (1 GiB)
};

class Reader {
 public:
  // Throws ReadError (offset 0 if the file cannot be read at all).
  static Reader Open(const std::string& path, ReaderLimits limits = {});
  explicit Reader(std::vector<uint8_t> bytes, ReaderLimits limits = {});

  const Header& header() const noexcept { return header_; }
  const std::map<uint16_t, Schema>& schemas() const noexcept { return schemas_; }
  const std::map<uint16_t, Channel>& channels() const noexcept { return channels_; }
  // Where the first Schema / Channel record with `id` is (for a record inside a chunk, the
  // Chunk record's offset); 0 if there is none.
  uint64_t schema_offset(uint16_t id) const;
  uint64_t channel_offset(uint16_t id) const;
  // Every message, in file order.
  const std::vector<Message>& messages() const noexcept { return messages_; }
  bool has_summary() const noexcept { return footer_.summary_start != 0; }
  const Footer& footer() const noexcept { return footer_; }
  const Statistics& statistics() const noexcept { return statistics_; }
  const std::vector<ChunkIndex>& chunk_indexes() const noexcept { return chunk_indexes_; }
  // Every Metadata record, in file order, and the summary's indexes of them.
  const std::vector<Metadata>& metadata() const noexcept { return metadata_; }
  const std::vector<MetadataIndex>& metadata_indexes() const noexcept { return metadata_indexes_; }
  // The first Metadata record named `name`; null if there is none.
  const Metadata* FindMetadata(const std::string& name) const;

  // Messages with log_time in [start, end], by log_time, found through the summary's chunk
  // indexes and the message indexes alone (the way a seeking reader finds them).
  std::vector<const Message*> MessagesInRange(Timestamp start, Timestamp end) const;

 private:
  struct ChunkInfo {
    uint64_t length = 0;
    ChunkIndex fields;                          // as the chunk record states them
    std::map<uint64_t, std::size_t> by_offset;  // offset in the chunk's records -> message
  };
  struct MessageIndexRecord {
    uint16_t channel_id = 0;
    std::vector<std::pair<Timestamp, uint64_t>> entries;
  };

  void ReadFooter();
  void ReadDataSection(uint64_t limit);
  void ReadRecord(uint8_t op, uint64_t at, ByteCursor& c);
  void ReadChunk(uint64_t at, ByteCursor& c);
  void ReadChunkRecords(uint64_t chunk_at, std::span<const uint8_t> records, ChunkInfo& info);
  void AddSchema(Schema s, uint64_t at);
  void AddChannel(Channel ch, uint64_t at);
  // reader_summary.cpp
  void ReadSummary();
  void ReadSummaryOffsets(uint64_t begin, uint64_t end);
  void CheckChunkIndexes() const;
  void CheckMetadataIndexes() const;
  void CheckStatistics() const;

  ReaderLimits limits_;
  std::vector<uint8_t> bytes_;
  uint64_t footer_at_ = 0;
  uint64_t data_end_ = 0;  // first byte after the Data End record
  Header header_;
  Footer footer_;
  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;
  std::map<uint16_t, uint64_t> schema_offsets_, channel_offsets_;
  std::vector<Message> messages_;
  std::map<uint64_t, ChunkInfo> chunks_;                    // by file offset
  std::map<uint64_t, MessageIndexRecord> message_indexes_;  // by file offset
  Statistics statistics_;
  bool has_statistics_ = false;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<Metadata> metadata_;
  struct MetadataRecord {
    std::size_t index = 0;  // in metadata_
    uint64_t length = 0;    // of the whole record
  };
  std::map<uint64_t, MetadataRecord> metadata_records_;  // by file offset
  std::vector<MetadataIndex> metadata_indexes_;
};

}  // namespace swima::mcap
