// The summary half of Reader: the summary section's records, its CRC, the Summary Offset
// groups, and the check of every index against the data section it points into.
#include <algorithm>

#include "mcap/crc32.h"
#include "mcap/reader.h"

namespace swima::mcap {

void Reader::ReadSummary() {
  const Footer& f = footer_;
  if (f.summary_start == 0) {
    if (f.summary_offset_start != 0)
      throw ReadError(footer_at_, "Footer has summary_offset_start but no summary_start");
    return;
  }
  if (f.summary_start < data_end_ || f.summary_start > footer_at_)
    throw ReadError(footer_at_, "Footer's summary_start " + std::to_string(f.summary_start) +
                                    " is outside " + std::to_string(data_end_) + ".." +
                                    std::to_string(footer_at_));
  const uint64_t offsets_at = f.summary_offset_start ? f.summary_offset_start : footer_at_;
  if (offsets_at < f.summary_start || offsets_at > footer_at_)
    throw ReadError(footer_at_, "Footer's summary_offset_start " + std::to_string(offsets_at) +
                                    " is outside the summary");
  if (f.summary_crc != 0) {
    // From the summary's first byte through the footer's summary_offset_start field.
    const uint64_t crc_end = footer_at_ + kRecordPrefixSize + 16;
    const uint32_t got = ComputeCrc32(bytes_.data() + f.summary_start, crc_end - f.summary_start);
    if (got != f.summary_crc)
      throw ReadError(crc_end, "summary CRC mismatch: the Footer says " +
                                   std::to_string(f.summary_crc) + ", the summary gives " +
                                   std::to_string(got));
  }
  const std::map<uint16_t, Schema> data_schemas = schemas_;
  const std::map<uint16_t, Channel> data_channels = channels_;
  uint64_t at = f.summary_start;
  while (at < offsets_at) {
    if (offsets_at - at < kRecordPrefixSize)
      throw ReadError(at, "a summary record prefix cut short");
    ByteCursor prefix(bytes_, at, at + kRecordPrefixSize, "record");
    const uint8_t op = prefix.U8();
    const uint64_t length = prefix.U64();
    const uint64_t content = at + kRecordPrefixSize;
    if (length > offsets_at - content)
      throw ReadError(at, OpcodeName(op) + " record length " + std::to_string(length) +
                              " runs past the summary section");
    ByteCursor c(bytes_, content, content + length,
                 OpcodeName(op) + " record at offset " + std::to_string(at));
    switch (static_cast<Opcode>(op)) {
      case Opcode::kSchema:
      case Opcode::kChannel:
        ReadRecord(op, at, c);  // must equal the data section's record of the same id
        break;
      case Opcode::kChunkIndex: {
        ChunkIndex ci;
        ci.message_start_time = c.U64();
        ci.message_end_time = c.U64();
        ci.chunk_start_offset = c.U64();
        ci.chunk_length = c.U64();
        ci.message_index_offsets = c.U16U64Map();
        ci.message_index_length = c.U64();
        ci.compression = c.String();
        ci.compressed_size = c.U64();
        ci.uncompressed_size = c.U64();
        chunk_indexes_.push_back(std::move(ci));
        break;
      }
      case Opcode::kMetadataIndex: {
        MetadataIndex mi;
        mi.offset = c.U64();
        mi.length = c.U64();
        mi.name = c.String();
        metadata_indexes_.push_back(std::move(mi));
        break;
      }
      case Opcode::kStatistics: {
        Statistics& s = statistics_;
        s.message_count = c.U64();
        s.schema_count = c.U16();
        s.channel_count = c.U32();
        s.attachment_count = c.U32();
        s.metadata_count = c.U32();
        s.chunk_count = c.U32();
        s.message_start_time = c.U64();
        s.message_end_time = c.U64();
        s.channel_message_counts = c.U16U64Map();
        has_statistics_ = true;
        break;
      }
      case Opcode::kMessage:
      case Opcode::kChunk:
      case Opcode::kMessageIndex:
      case Opcode::kHeader:
      case Opcode::kFooter:
      case Opcode::kDataEnd:
        throw ReadError(at, OpcodeName(op) + " record in the summary section");
      default:
        break;
    }
    at = content + length;
  }
  if (schemas_ != data_schemas || channels_ != data_channels)
    throw ReadError(f.summary_start, "the summary has a Schema or Channel the data section lacks");
  ReadSummaryOffsets(offsets_at, footer_at_);
  CheckChunkIndexes();
  CheckMetadataIndexes();
  CheckStatistics();
}

void Reader::ReadSummaryOffsets(uint64_t begin, uint64_t end) {
  for (uint64_t at = begin; at < end;) {
    ByteCursor prefix(bytes_, at, end, "Summary Offset section");
    const uint8_t op = prefix.U8();
    const uint64_t length = prefix.U64();
    if (op != static_cast<uint8_t>(Opcode::kSummaryOffset))
      throw ReadError(at, OpcodeName(op) + " record in the Summary Offset section");
    ByteCursor c(bytes_, prefix.pos(), prefix.pos() + std::min(length, prefix.remaining()),
                 "SummaryOffset record at offset " + std::to_string(at));
    if (length > prefix.remaining()) c.Fail("length " + std::to_string(length) + " runs past");
    SummaryOffset g;
    g.group_opcode = c.U8();
    g.group_start = c.U64();
    g.group_length = c.U64();
    if (g.group_start < footer_.summary_start || g.group_length > end - g.group_start ||
        g.group_start + g.group_length > begin)
      throw ReadError(at, "SummaryOffset group " + OpcodeName(g.group_opcode) +
                              " points outside the summary section");
    if (g.group_length > 0 && bytes_[g.group_start] != g.group_opcode)
      throw ReadError(at, "SummaryOffset group " + OpcodeName(g.group_opcode) + " starts at a " +
                              OpcodeName(bytes_[g.group_start]) + " record");
    at = prefix.pos() + length;
  }
}

void Reader::CheckChunkIndexes() const {
  for (const ChunkIndex& ci : chunk_indexes_) {
    const std::string what = "ChunkIndex for offset " + std::to_string(ci.chunk_start_offset);
    const auto chunk = chunks_.find(ci.chunk_start_offset);
    if (chunk == chunks_.end())
      throw ReadError(ci.chunk_start_offset, what + ": no Chunk record starts there");
    const ChunkIndex& f = chunk->second.fields;
    if (chunk->second.length != ci.chunk_length || f.compressed_size != ci.compressed_size ||
        f.uncompressed_size != ci.uncompressed_size || f.compression != ci.compression ||
        f.message_start_time != ci.message_start_time || f.message_end_time != ci.message_end_time)
      throw ReadError(ci.chunk_start_offset, what + ": the Chunk record disagrees with it");
    for (const auto& [channel, offset] : ci.message_index_offsets) {
      const auto index = message_indexes_.find(offset);
      if (index == message_indexes_.end() || index->second.channel_id != channel)
        throw ReadError(offset, what + ": no MessageIndex of channel " + std::to_string(channel) +
                                    " starts there");
      for (const auto& [log_time, inner] : index->second.entries) {
        const auto m = chunk->second.by_offset.find(inner);
        if (m == chunk->second.by_offset.end() || messages_[m->second].channel_id != channel ||
            messages_[m->second].log_time != log_time)
          throw ReadError(offset, "MessageIndex entry (" + std::to_string(log_time) + ", " +
                                      std::to_string(inner) +
                                      ") names no such message in its chunk");
      }
    }
  }
}

void Reader::CheckMetadataIndexes() const {
  for (const MetadataIndex& mi : metadata_indexes_) {
    const auto r = metadata_records_.find(mi.offset);
    if (r == metadata_records_.end() || r->second.length != mi.length ||
        metadata_[r->second.index].name != mi.name)
      throw ReadError(mi.offset, "MetadataIndex \"" + mi.name + "\" (length " +
                                     std::to_string(mi.length) +
                                     "): no Metadata record of that name and length starts there");
  }
}

void Reader::CheckStatistics() const {
  if (!has_statistics_) return;
  std::map<uint16_t, uint64_t> counts;
  for (const Message& m : messages_) ++counts[m.channel_id];
  const Statistics& s = statistics_;
  if (s.message_count != messages_.size() || s.chunk_count != chunks_.size() ||
      s.metadata_count != metadata_.size() ||
      (!s.channel_message_counts.empty() && s.channel_message_counts != counts))
    throw ReadError(
        footer_.summary_start,
        "Statistics disagree with the data section: " + std::to_string(s.message_count) +
            " messages in " + std::to_string(s.chunk_count) + " chunks and " +
            std::to_string(s.metadata_count) + " metadata records stated, " +
            std::to_string(messages_.size()) + " in " + std::to_string(chunks_.size()) + " and " +
            std::to_string(metadata_.size()) + " found");
}

std::vector<const Message*> Reader::MessagesInRange(Timestamp start, Timestamp end) const {
  std::vector<const Message*> out;
  for (const ChunkIndex& ci : chunk_indexes_) {
    if (ci.message_end_time < start || ci.message_start_time > end) continue;
    const ChunkInfo& chunk = chunks_.at(ci.chunk_start_offset);  // checked at load
    for (const auto& [channel, offset] : ci.message_index_offsets)
      for (const auto& [t, inner] : message_indexes_.at(offset).entries)
        if (t >= start && t <= end) out.push_back(&messages_[chunk.by_offset.at(inner)]);
  }
  // by log time, then in file order (messages_ is in file order)
  std::sort(out.begin(), out.end(), [](const Message* a, const Message* b) {
    return a->log_time != b->log_time ? a->log_time < b->log_time : a < b;
  });
  return out;
}

}  // namespace swima::mcap
