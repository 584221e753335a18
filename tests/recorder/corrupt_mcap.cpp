// corrupt_mcap: from a real recording, damaged copies for `swarm replay` to refuse (issue #15,
// "Hostile inputs"): truncations at every section boundary and inside a chunk, wrong magic,
// wrong CRCs, oversize lengths, a schema that does not parse and a payload that is not CDR.
// With --strip-metadata: a sound copy without its Metadata records (no swarm_mission).
//
//   corrupt_mcap RECORDING.mcap OUT_DIR     # writes OUT_DIR/NN_what.mcap, prints their names
//   corrupt_mcap --strip-metadata RECORDING.mcap OUT.mcap
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mcap/reader.h"
#include "mcap/writer.h"

namespace {

using Bytes = std::vector<uint8_t>;
namespace mcap = swima::mcap;

struct Record {
  uint8_t op;
  uint64_t at, length;  // length: of the content
};

uint64_t U64At(const Bytes& b, uint64_t at) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | b.at(at + static_cast<uint64_t>(i));
  return v;
}

void PutU64(Bytes& b, uint64_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i)
    b.at(at + static_cast<uint64_t>(i)) = static_cast<uint8_t>(v >> 8 * i);
}

void PutU32(Bytes& b, uint64_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i)
    b.at(at + static_cast<uint64_t>(i)) = static_cast<uint8_t>(v >> 8 * i);
}

// The top-level records between the magics, in file order (the file is a good one).
std::vector<Record> Records(const Bytes& b) {
  std::vector<Record> out;
  for (uint64_t at = mcap::kMagicSize;
       at + mcap::kRecordPrefixSize <= b.size() - mcap::kMagicSize;) {
    const Record r{b[at], at, U64At(b, at + 1)};
    out.push_back(r);
    at += mcap::kRecordPrefixSize + r.length;
  }
  return out;
}

const Record& First(const std::vector<Record>& records, mcap::Opcode op) {
  for (const Record& r : records)
    if (r.op == static_cast<uint8_t>(op)) return r;
  throw std::runtime_error("the recording has no " + mcap::OpcodeName(static_cast<uint8_t>(op)));
}

void Save(const std::string& path, const Bytes& b) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

// The recording written again by mcap::Writer with `edit` applied to each schema and message,
// with or without its Metadata records.
Bytes Rewritten(const std::string& in, const std::string& tmp,
                const std::function<void(mcap::Schema&)>& edit_schema,
                const std::function<void(mcap::Message&)>& edit_message,
                bool keep_metadata = true) {
  const mcap::Reader r = mcap::Reader::Open(in);
  {
    mcap::WriterOptions o;
    o.profile = r.header().profile;
    mcap::Writer w(tmp, o);
    for (auto [id, s] : r.schemas()) {
      edit_schema(s);
      if (w.AddSchema(s.name, s.encoding, s.data) != id) throw std::runtime_error("schema ids");
    }
    for (const auto& [id, c] : r.channels())
      if (w.AddChannel(c.schema_id, c.topic, c.message_encoding, c.metadata) != id)
        throw std::runtime_error("channel ids");
    if (keep_metadata)
      for (const mcap::Metadata& m : r.metadata()) w.AddMetadata(m.name, m.metadata);
    for (mcap::Message m : r.messages()) {
      edit_message(m);
      w.Write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data);
    }
    w.Close();
  }
  std::ifstream f(tmp, std::ios::binary);
  Bytes out((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::remove(tmp.c_str());
  return out;
}

uint16_t ChannelOf(const std::string& in, const std::string& topic) {
  const mcap::Reader r = mcap::Reader::Open(in);
  for (const auto& [id, c] : r.channels())
    if (c.topic == topic) return id;
  throw std::runtime_error("the recording has no channel " + topic);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--strip-metadata") == 0) {
    // a sound recording without its swarm_mission (as an older swarm wrote them)
    Save(argv[3], Rewritten(
                      argv[2], std::string(argv[3]) + ".tmp", [](mcap::Schema&) {},
                      [](mcap::Message&) {}, false));
    return 0;
  }
  if (argc != 3) {
    std::fprintf(stderr,
                 "usage: corrupt_mcap RECORDING.mcap OUT_DIR\n"
                 "       corrupt_mcap --strip-metadata RECORDING.mcap OUT.mcap\n");
    return 2;
  }
  const std::string in = argv[1], dir = argv[2];
  std::ifstream f(in, std::ios::binary);
  const Bytes good((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const std::vector<Record> records = Records(good);
  const Record& header = First(records, mcap::Opcode::kHeader);
  const Record& chunk = First(records, mcap::Opcode::kChunk);
  const Record& data_end = First(records, mcap::Opcode::kDataEnd);
  const uint64_t footer_at = good.size() - mcap::kMagicSize - mcap::kFooterRecordSize;
  const uint64_t summary_start = U64At(good, footer_at + 9);
  const uint64_t summary_offset_start = U64At(good, footer_at + 17);
  const uint64_t chunk_content = chunk.at + mcap::kRecordPrefixSize;
  const uint64_t chunk_records = chunk_content + 28 + 4 + 4 + 8;  // compression is "zstd"

  int n = 0;
  const auto emit = [&](const std::string& what, const Bytes& b) {
    char name[160];
    std::snprintf(name, sizeof name, "%s/%02d_%s.mcap", dir.c_str(), ++n, what.c_str());
    Save(name, b);
    std::printf("%s\n", name);
  };
  const auto cut = [&](const std::string& what, uint64_t size) {
    emit("cut_" + what, Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(size)));
  };
  const auto edit = [&](const std::string& what, const std::function<void(Bytes&)>& change) {
    Bytes b = good;
    change(b);
    emit(what, b);
  };
  cut("empty", 0);
  cut("after_magic", mcap::kMagicSize);
  cut("after_header", header.at + mcap::kRecordPrefixSize + header.length);
  cut("mid_chunk", chunk.at + (mcap::kRecordPrefixSize + chunk.length) / 2);
  cut("after_chunk", chunk.at + mcap::kRecordPrefixSize + chunk.length);
  cut("at_data_end", data_end.at);
  cut("at_summary", summary_start);
  cut("at_summary_offsets", summary_offset_start);
  cut("at_footer", footer_at);
  cut("before_closing_magic", good.size() - 1);
  edit("wrong_magic", [](Bytes& b) { b[1] = 'X'; });
  edit("wrong_closing_magic", [](Bytes& b) { b[b.size() - 2] ^= 0x40; });
  edit("flipped_chunk_byte", [&](Bytes& b) { b[chunk_records + 40] ^= 0x10; });
  edit("bad_chunk_crc", [&](Bytes& b) { b[chunk_content + 24] ^= 0x01; });
  edit("bad_data_end_crc", [&](Bytes& b) { b[data_end.at + mcap::kRecordPrefixSize] ^= 0x01; });
  edit("bad_summary_crc", [&](Bytes& b) { b[footer_at + 25] ^= 0x01; });
  edit("oversize_record_length", [&](Bytes& b) { PutU64(b, chunk.at + 1, uint64_t{1} << 62); });
  edit("oversize_string_length",
       [&](Bytes& b) { PutU32(b, header.at + mcap::kRecordPrefixSize, 0xFFFFFFF0u); });
  edit("oversize_uncompressed_size",
       [&](Bytes& b) { PutU64(b, chunk_content + 16, uint64_t{1} << 40); });
  edit("summary_start_outside", [&](Bytes& b) { PutU64(b, footer_at + 9, good.size() * 2); });

  const std::string tmp = dir + "/rewrite.tmp";
  const auto keep_message = [](mcap::Message&) {};
  emit("schema_does_not_parse", Rewritten(
                                    in, tmp,
                                    [](mcap::Schema& s) {
                                      if (s.name == "swarm_msgs/msg/AgentTelemetry")
                                        s.data = "uint32 agent_id\nfloat64 x y z w\n";
                                    },
                                    keep_message));
  const uint16_t telemetry = ChannelOf(in, "/swarm/agent_telemetry");
  emit("payload_not_cdr", Rewritten(
                              in, tmp, [](mcap::Schema&) {},
                              [&](mcap::Message& m) {
                                if (m.channel_id == telemetry && m.sequence == 3) m.data.resize(6);
                              }));
  return 0;
}
