#include "mcap/writer.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "mcap/byte_sink.h"

namespace swima::mcap {
namespace {

void WriteSchemaRecord(ByteSink& s, const Schema& schema) {
  const std::size_t at = s.BeginRecord(Opcode::kSchema);
  s.U16(schema.id);
  s.String(schema.name);
  s.String(schema.encoding);
  s.String(schema.data);  // uint32 length-prefixed bytes
  s.EndRecord(at);
}

void WriteChannelRecord(ByteSink& s, const Channel& c) {
  const std::size_t at = s.BeginRecord(Opcode::kChannel);
  s.U16(c.id);
  s.U16(c.schema_id);
  s.String(c.topic);
  s.String(c.message_encoding);
  s.StringMap(c.metadata);
  s.EndRecord(at);
}

}  // namespace

Writer::Writer(const std::string& path, WriterOptions options)
    : options_(std::move(options)), path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  std::vector<uint8_t> head(std::begin(kMagic), std::end(kMagic));
  ByteSink s(head);
  const std::size_t at = s.BeginRecord(Opcode::kHeader);
  s.String(options_.profile);
  s.String(options_.library);
  s.EndRecord(at);
  Emit(head);
}

Writer::~Writer() {
  try {
    Close();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; Close() reports
  }
}

uint16_t Writer::AddSchema(const std::string& name, const std::string& encoding,
                           const std::string& data) {
  if (schemas_.size() >= 0xFFFE) throw std::invalid_argument("mcap: too many schemas");
  Schema s{static_cast<uint16_t>(schemas_.size() + 1), name, encoding, data};
  ByteSink sink(chunk_);
  WriteSchemaRecord(sink, s);
  schemas_.push_back(std::move(s));
  ++stats_.schema_count;
  return schemas_.back().id;
}

uint16_t Writer::AddChannel(uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size())
    throw std::invalid_argument("mcap: channel " + topic + " names unknown schema " +
                                std::to_string(schema_id));
  if (channels_.size() >= 0xFFFE) throw std::invalid_argument("mcap: too many channels");
  Channel c{static_cast<uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding,
            metadata};
  ByteSink sink(chunk_);
  WriteChannelRecord(sink, c);
  channels_.push_back(std::move(c));
  ++stats_.channel_count;
  return channels_.back().id;
}

void Writer::Write(uint16_t channel_id, uint32_t sequence, Timestamp log_time,
                   Timestamp publish_time, std::span<const uint8_t> data) {
  if (!file_) throw std::invalid_argument("mcap: write after Close()");
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::invalid_argument("mcap: message on unknown channel " + std::to_string(channel_id));
  chunk_index_entries_[channel_id].emplace_back(log_time, chunk_.size());
  ByteSink s(chunk_);
  const std::size_t at = s.BeginRecord(Opcode::kMessage);
  s.U16(channel_id);
  s.U32(sequence);
  s.U64(log_time);
  s.U64(publish_time);
  s.Bytes(data);
  s.EndRecord(at);

  chunk_start_time_ = chunk_has_messages_ ? std::min(chunk_start_time_, log_time) : log_time;
  chunk_end_time_ = chunk_has_messages_ ? std::max(chunk_end_time_, log_time) : log_time;
  chunk_has_messages_ = true;
  stats_.message_start_time =
      stats_.message_count ? std::min(stats_.message_start_time, log_time) : log_time;
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_.size() >= options_.chunk_size_bytes) FlushChunk();
}

void Writer::AddMetadata(const std::string& name,
                         const std::map<std::string, std::string>& metadata) {
  if (!file_) throw std::invalid_argument("mcap: metadata after Close()");
  scratch_.clear();
  ByteSink s(scratch_);
  const std::size_t at = s.BeginRecord(Opcode::kMetadata);
  s.String(name);
  s.StringMap(metadata);
  s.EndRecord(at);
  metadata_indexes_.push_back({offset_, scratch_.size(), name});
  Emit(scratch_);
  ++stats_.metadata_count;
}

void Writer::FlushChunk() {
  if (chunk_.empty()) return;
  ChunkIndex index;
  index.message_start_time = chunk_start_time_;
  index.message_end_time = chunk_end_time_;
  index.chunk_start_offset = offset_;
  index.compression = CompressionName(options_.compression);
  index.uncompressed_size = chunk_.size();

  scratch_.clear();
  ByteSink s(scratch_);
  const std::size_t at = s.BeginRecord(Opcode::kChunk);
  s.U64(chunk_start_time_);
  s.U64(chunk_end_time_);
  s.U64(chunk_.size());
  s.U32(ComputeCrc32(chunk_.data(), chunk_.size()));
  s.String(index.compression);
  const std::size_t records_at = scratch_.size();
  s.U64(0);
  Compress(options_.compression, chunk_, options_.zstd_level, scratch_);
  index.compressed_size = scratch_.size() - records_at - 8;
  for (int i = 0; i < 8; ++i)
    scratch_[records_at + i] = static_cast<uint8_t>(index.compressed_size >> (8 * i));
  s.EndRecord(at);
  Emit(scratch_);
  index.chunk_length = offset_ - index.chunk_start_offset;

  const uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_entries_) {
    scratch_.clear();
    ByteSink m(scratch_);
    const std::size_t rec = m.BeginRecord(Opcode::kMessageIndex);
    m.U16(channel);
    const std::size_t arr = m.BeginLength32();
    for (const auto& [t, off] : entries) m.U64(t), m.U64(off);
    m.EndLength32(arr);
    m.EndRecord(rec);
    index.message_index_offsets[channel] = offset_;
    Emit(scratch_);
  }
  index.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;

  chunk_.clear();
  chunk_index_entries_.clear();
  chunk_has_messages_ = false;
  chunk_start_time_ = chunk_end_time_ = 0;
}

void Writer::WriteSummary() {
  std::vector<uint8_t> summary;
  ByteSink s(summary);
  const uint64_t summary_start = offset_;
  std::vector<SummaryOffset> groups;
  auto group = [&](Opcode op, auto&& write_all) {
    const uint64_t start = summary_start + summary.size();
    write_all();
    const uint64_t length = summary_start + summary.size() - start;
    if (length > 0) groups.push_back({static_cast<uint8_t>(op), start, length});
  };
  group(Opcode::kSchema, [&] {
    for (const Schema& sc : schemas_) WriteSchemaRecord(s, sc);
  });
  group(Opcode::kChannel, [&] {
    for (const Channel& c : channels_) WriteChannelRecord(s, c);
  });
  group(Opcode::kStatistics, [&] {
    const std::size_t at = s.BeginRecord(Opcode::kStatistics);
    s.U64(stats_.message_count);
    s.U16(stats_.schema_count);
    s.U32(stats_.channel_count);
    s.U32(stats_.attachment_count);
    s.U32(stats_.metadata_count);
    s.U32(stats_.chunk_count);
    s.U64(stats_.message_start_time);
    s.U64(stats_.message_end_time);
    s.U16U64Map(stats_.channel_message_counts);
    s.EndRecord(at);
  });
  group(Opcode::kMetadataIndex, [&] {
    for (const MetadataIndex& m : metadata_indexes_) {
      const std::size_t at = s.BeginRecord(Opcode::kMetadataIndex);
      s.U64(m.offset);
      s.U64(m.length);
      s.String(m.name);
      s.EndRecord(at);
    }
  });
  group(Opcode::kChunkIndex, [&] {
    for (const ChunkIndex& c : chunk_indexes_) {
      const std::size_t at = s.BeginRecord(Opcode::kChunkIndex);
      s.U64(c.message_start_time);
      s.U64(c.message_end_time);
      s.U64(c.chunk_start_offset);
      s.U64(c.chunk_length);
      s.U16U64Map(c.message_index_offsets);
      s.U64(c.message_index_length);
      s.String(c.compression);
      s.U64(c.compressed_size);
      s.U64(c.uncompressed_size);
      s.EndRecord(at);
    }
  });
  const uint64_t summary_offset_start = summary_start + summary.size();
  for (const SummaryOffset& g : groups) {
    const std::size_t at = s.BeginRecord(Opcode::kSummaryOffset);
    s.U8(g.group_opcode);
    s.U64(g.group_start);
    s.U64(g.group_length);
    s.EndRecord(at);
  }
  // The footer's CRC covers the summary up to and including its own summary_offset_start.
  s.U8(static_cast<uint8_t>(Opcode::kFooter));
  s.U64(kFooterContentSize);
  s.U64(summary_start);
  s.U64(summary_offset_start);
  in_summary_ = true;
  Emit(summary);
  summary.clear();
  s.U32(summary_crc_.Value());
  s.Bytes(kMagic);
  Emit(summary);
}

void Writer::Close() {
  if (!file_) return;
  FlushChunk();
  std::vector<uint8_t> end;
  ByteSink s(end);
  const std::size_t at = s.BeginRecord(Opcode::kDataEnd);
  s.U32(data_crc_.Value());  // every byte before this record, the magic included
  s.EndRecord(at);
  Emit(end);
  WriteSummary();
  const bool ok = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

void Writer::Emit(std::span<const uint8_t> bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  offset_ += bytes.size();
  (in_summary_ ? summary_crc_ : data_crc_).Update(bytes.data(), bytes.size());
}

}  // namespace swima::mcap
