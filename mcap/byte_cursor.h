// Reading MCAP's little-endian fields from a byte range, bounds-checked: a field that runs past
// the range throws ReadError naming the absolute file offset where it starts.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>

namespace swima::mcap {

// A damaged or unreadable file: what() is "offset N: <what is wrong>".
class ReadError : public std::runtime_error {
 public:
  ReadError(uint64_t offset, const std::string& message);
  uint64_t offset() const noexcept { return offset_; }

 private:
  uint64_t offset_;
};

// Reads fields of [begin, end) of `bytes`, whose element 0 is at file offset `base_offset`
// (non-zero for the records inside a decompressed chunk, which name the chunk's offset).
class ByteCursor {
 public:
  ByteCursor(std::span<const uint8_t> bytes, uint64_t begin, uint64_t end, std::string context,
             uint64_t base_offset = 0);

  uint8_t U8();
  uint16_t U16();
  uint32_t U32();
  uint64_t U64();
  std::string String();  // u32 length + bytes
  std::span<const uint8_t> Bytes(uint64_t size);
  std::map<std::string, std::string> StringMap();  // u32 byte length + (string, string)...
  std::map<uint16_t, uint64_t> U16U64Map();        // u32 byte length + (u16, u64)...

  uint64_t pos() const noexcept { return pos_; }
  uint64_t remaining() const noexcept { return end_ - pos_; }
  uint64_t FileOffset() const noexcept { return base_ + pos_; }
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  const uint8_t* Take(uint64_t size, const char* field);

  std::span<const uint8_t> bytes_;
  uint64_t pos_, end_;
  std::string context_;
  uint64_t base_;
};

}  // namespace swima::mcap
