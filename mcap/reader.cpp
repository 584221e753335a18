#include "mcap/reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "mcap/compression.h"
#include "mcap/crc32.h"

namespace swima::mcap {

std::string OpcodeName(uint8_t opcode) {
  static const char* const kNames[] = {
      "",         "Header",        "Footer",        "Schema",     "Channel",         "Message",
      "Chunk",    "MessageIndex",  "ChunkIndex",    "Attachment", "AttachmentIndex", "Statistics",
      "Metadata", "MetadataIndex", "SummaryOffset", "DataEnd"};
  if (opcode >= 1 && opcode <= 0x0F) return kNames[opcode];
  char buf[24];
  std::snprintf(buf, sizeof buf, "opcode 0x%02x", opcode);
  return buf;
}

Reader Reader::Open(const std::string& path, ReaderLimits limits) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ReadError(0, path + ": cannot open: " + std::strerror(errno));
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) throw ReadError(0, path + ": read failed");
  return Reader(std::move(bytes), limits);
}

Reader::Reader(std::vector<uint8_t> bytes, ReaderLimits limits)
    : limits_(limits), bytes_(std::move(bytes)) {
  const uint64_t size = bytes_.size();
  if (size < kMagicSize || std::memcmp(bytes_.data(), kMagic, kMagicSize) != 0)
    throw ReadError(0, size < kMagicSize ? "file of " + std::to_string(size) +
                                               " bytes is too short for the MCAP magic"
                                         : "not an MCAP file (wrong magic)");
  const bool closed = size >= 2 * kMagicSize + kFooterRecordSize &&
                      std::memcmp(bytes_.data() + size - kMagicSize, kMagic, kMagicSize) == 0;
  // A file cut short: scan what is there, so the error names the record that was cut.
  ReadDataSection(closed ? size - kMagicSize - kFooterRecordSize : size);
  if (!closed)
    throw ReadError(size, "the file ends without the closing MCAP magic (truncated or not closed)");
  footer_at_ = size - kMagicSize - kFooterRecordSize;
  if (data_end_ > footer_at_)
    throw ReadError(footer_at_, "the Data End record overlaps the footer");
  ReadFooter();
  ReadSummary();
}

void Reader::ReadFooter() {
  ByteCursor c(bytes_, footer_at_, footer_at_ + kFooterRecordSize, "Footer");
  const uint8_t op = c.U8();
  const uint64_t length = c.U64();
  if (op != static_cast<uint8_t>(Opcode::kFooter) || length != kFooterContentSize)
    throw ReadError(footer_at_, "no Footer record before the closing magic (found " +
                                    OpcodeName(op) + " of length " + std::to_string(length) + ")");
  footer_.summary_start = c.U64();
  footer_.summary_offset_start = c.U64();
  footer_.summary_crc = c.U32();
}

void Reader::ReadDataSection(uint64_t limit) {
  uint64_t at = kMagicSize;
  bool first = true;
  Crc32 crc;
  crc.Update(bytes_.data(), kMagicSize);
  for (;;) {
    if (at + kRecordPrefixSize > limit)
      throw ReadError(at, "the data section ends without a Data End record (truncated?)");
    ByteCursor prefix(bytes_, at, at + kRecordPrefixSize, "record");
    const uint8_t op = prefix.U8();
    const uint64_t length = prefix.U64();
    const uint64_t content = at + kRecordPrefixSize;
    if (length > limit - content)
      throw ReadError(at, OpcodeName(op) + " record length " + std::to_string(length) +
                              " runs past the end of the data section at offset " +
                              std::to_string(limit) + " (truncated, or an oversize length)");
    if (first && op != static_cast<uint8_t>(Opcode::kHeader))
      throw ReadError(at, "the first record is " + OpcodeName(op) + ", not Header");
    ByteCursor c(bytes_, content, content + length,
                 OpcodeName(op) + " record at offset " + std::to_string(at));
    if (op == static_cast<uint8_t>(Opcode::kDataEnd)) {
      const uint32_t stored = c.U32();
      if (stored != 0 && stored != crc.Value())
        throw ReadError(at, "data section CRC mismatch: DataEnd says " + std::to_string(stored) +
                                ", the bytes before it give " + std::to_string(crc.Value()));
      data_end_ = content + length;
      return;
    }
    ReadRecord(op, at, c);
    first = false;
    crc.Update(bytes_.data() + at, kRecordPrefixSize + length);
    at = content + length;
  }
}

void Reader::ReadRecord(uint8_t op, uint64_t at, ByteCursor& c) {
  switch (static_cast<Opcode>(op)) {
    case Opcode::kHeader:
      if (at != kMagicSize) throw ReadError(at, "a second Header record");
      header_.profile = c.String();
      header_.library = c.String();
      return;
    case Opcode::kSchema: {
      Schema s;
      s.id = c.U16();
      s.name = c.String();
      s.encoding = c.String();
      s.data = c.String();
      AddSchema(std::move(s), at);
      return;
    }
    case Opcode::kChannel: {
      Channel ch;
      ch.id = c.U16();
      ch.schema_id = c.U16();
      ch.topic = c.String();
      ch.message_encoding = c.String();
      ch.metadata = c.StringMap();
      AddChannel(std::move(ch), at);
      return;
    }
    case Opcode::kMessage: {
      Message m;
      m.channel_id = c.U16();
      m.sequence = c.U32();
      m.log_time = c.U64();
      m.publish_time = c.U64();
      m.file_offset = at;
      const auto data = c.Bytes(c.remaining());
      m.data.assign(data.begin(), data.end());
      if (!channels_.count(m.channel_id))
        throw ReadError(at, "Message on channel " + std::to_string(m.channel_id) +
                                " before any Channel record with that id");
      messages_.push_back(std::move(m));
      return;
    }
    case Opcode::kChunk:
      ReadChunk(at, c);
      return;
    case Opcode::kMessageIndex: {
      MessageIndexRecord r;
      r.channel_id = c.U16();
      const uint32_t size = c.U32();
      if (size > c.remaining() || size % 16 != 0)
        c.Fail("entries of " + std::to_string(size) +
               " bytes (not a multiple of 16 within the "
               "record)");
      for (uint32_t i = 0; i < size / 16; ++i) {
        const Timestamp t = c.U64();
        r.entries.emplace_back(t, c.U64());
      }
      message_indexes_[at] = std::move(r);
      return;
    }
    case Opcode::kMetadata: {
      Metadata m;
      m.name = c.String();
      m.metadata = c.StringMap();
      m.file_offset = at;
      metadata_records_[at] = {metadata_.size(), c.pos() + c.remaining() - at};
      metadata_.push_back(std::move(m));
      return;
    }
    case Opcode::kFooter:
      throw ReadError(at, "Footer record inside the data section");
    default:
      return;  // attachments, records of later versions: skipped, as the spec says
  }
}

const Metadata* Reader::FindMetadata(const std::string& name) const {
  for (const Metadata& m : metadata_)
    if (m.name == name) return &m;
  return nullptr;
}

uint64_t Reader::schema_offset(uint16_t id) const {
  const auto it = schema_offsets_.find(id);
  return it == schema_offsets_.end() ? 0 : it->second;
}

uint64_t Reader::channel_offset(uint16_t id) const {
  const auto it = channel_offsets_.find(id);
  return it == channel_offsets_.end() ? 0 : it->second;
}

void Reader::AddSchema(Schema s, uint64_t at) {
  if (s.id == 0) return;  // "a Schema record with an id of zero is invalid and ... ignored"
  schema_offsets_.emplace(s.id, at);
  auto [it, inserted] = schemas_.emplace(s.id, s);
  if (!inserted && !(it->second == s))
    throw ReadError(at, "Schema " + std::to_string(s.id) + " differs from an earlier one");
}

void Reader::AddChannel(Channel ch, uint64_t at) {
  if (ch.schema_id != 0 && !schemas_.count(ch.schema_id))
    throw ReadError(at, "Channel " + std::to_string(ch.id) + " (" + ch.topic + ") names schema " +
                            std::to_string(ch.schema_id) +
                            " before any Schema record with that id");
  channel_offsets_.emplace(ch.id, at);
  auto [it, inserted] = channels_.emplace(ch.id, ch);
  if (!inserted && !(it->second == ch))
    throw ReadError(at, "Channel " + std::to_string(ch.id) + " differs from an earlier one");
}

void Reader::ReadChunk(uint64_t at, ByteCursor& c) {
  ChunkInfo info;
  info.length = kRecordPrefixSize + c.remaining();
  ChunkIndex& f = info.fields;
  f.message_start_time = c.U64();
  f.message_end_time = c.U64();
  f.uncompressed_size = c.U64();
  const uint32_t stored_crc = c.U32();
  f.compression = c.String();
  const uint64_t records_at = c.FileOffset();
  f.compressed_size = c.U64();
  if (f.compressed_size > c.remaining())
    throw ReadError(records_at, "chunk records of " + std::to_string(f.compressed_size) +
                                    " bytes run past the Chunk record (" +
                                    std::to_string(c.remaining()) + " bytes left)");
  if (f.uncompressed_size > limits_.max_chunk_uncompressed_bytes)
    throw ReadError(at, "chunk uncompressed_size " + std::to_string(f.uncompressed_size) +
                            " is over the reader's limit of " +
                            std::to_string(limits_.max_chunk_uncompressed_bytes));
  std::vector<uint8_t> records;
  try {
    records = Decompress(f.compression, c.Bytes(f.compressed_size), f.uncompressed_size);
  } catch (const std::runtime_error& e) {
    throw ReadError(records_at + 8, std::string("chunk records: ") + e.what());
  }
  if (stored_crc != 0 && ComputeCrc32(records.data(), records.size()) != stored_crc)
    throw ReadError(at, "chunk CRC mismatch: the Chunk says " + std::to_string(stored_crc) +
                            ", its uncompressed records give " +
                            std::to_string(ComputeCrc32(records.data(), records.size())));
  ReadChunkRecords(at, records, info);
  chunks_[at] = std::move(info);
}

void Reader::ReadChunkRecords(uint64_t chunk_at, std::span<const uint8_t> records,
                              ChunkInfo& info) {
  uint64_t pos = 0;
  const auto fail = [&](uint64_t inner, const std::string& what) {
    throw ReadError(chunk_at, "in the Chunk's records at uncompressed offset " +
                                  std::to_string(inner) + ": " + what);
  };
  while (pos < records.size()) {
    if (records.size() - pos < kRecordPrefixSize) fail(pos, "a record prefix cut short");
    ByteCursor prefix(records, pos, pos + kRecordPrefixSize, "record");
    const uint8_t op = prefix.U8();
    const uint64_t length = prefix.U64();
    if (length > records.size() - pos - kRecordPrefixSize)
      fail(pos, OpcodeName(op) + " record length " + std::to_string(length) +
                    " runs past the chunk's records");
    if (op != static_cast<uint8_t>(Opcode::kSchema) &&
        op != static_cast<uint8_t>(Opcode::kChannel) &&
        op != static_cast<uint8_t>(Opcode::kMessage))
      fail(pos, OpcodeName(op) + " record inside a chunk");
    ByteCursor c(records, pos + kRecordPrefixSize, pos + kRecordPrefixSize + length,
                 OpcodeName(op));
    try {
      ReadRecord(op, chunk_at, c);
    } catch (const ReadError& e) {
      fail(pos, e.what());
    }
    if (op == static_cast<uint8_t>(Opcode::kMessage)) {
      const Message& m = messages_.back();
      if (m.log_time < info.fields.message_start_time || m.log_time > info.fields.message_end_time)
        fail(pos, "message log_time " + std::to_string(m.log_time) +
                      " outside the chunk's message_start_time..message_end_time");
      info.by_offset[pos] = messages_.size() - 1;
    }
    pos += kRecordPrefixSize + length;
  }
}

}  // namespace swima::mcap
