// Appending MCAP's little-endian fields to a byte buffer (the writer's side of byte_cursor.h).
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "mcap/records.h"

namespace swima::mcap {

class ByteSink {
 public:
  explicit ByteSink(std::vector<uint8_t>& out) : out_(out) {}

  void U8(uint8_t v) { out_.push_back(v); }
  void U16(uint16_t v) { Le(v, 2); }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void Bytes(std::span<const uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void String(const std::string& s) {
    U32(static_cast<uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }
  void StringMap(const std::map<std::string, std::string>& m) {
    const std::size_t at = BeginLength32();
    for (const auto& [k, v] : m) String(k), String(v);
    EndLength32(at);
  }
  void U16U64Map(const std::map<uint16_t, uint64_t>& m) {
    const std::size_t at = BeginLength32();
    for (const auto& [k, v] : m) U16(k), U64(v);
    EndLength32(at);
  }
  // <opcode><u64 length placeholder>; EndRecord(at) fills in the length.
  std::size_t BeginRecord(Opcode op) {
    U8(static_cast<uint8_t>(op));
    const std::size_t at = out_.size();
    U64(0);
    return at;
  }
  void EndRecord(std::size_t at) { Patch(at, out_.size() - at - 8, 8); }
  std::size_t BeginLength32() {
    const std::size_t at = out_.size();
    U32(0);
    return at;
  }
  void EndLength32(std::size_t at) { Patch(at, out_.size() - at - 4, 4); }

 private:
  void Le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void Patch(std::size_t at, uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_[at + i] = static_cast<uint8_t>(v >> (8 * i));
  }
  std::vector<uint8_t>& out_;
};

}  // namespace swima::mcap
