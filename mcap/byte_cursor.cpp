#include "mcap/byte_cursor.h"

#include <utility>

namespace swima::mcap {

ReadError::ReadError(uint64_t offset, const std::string& message)
    : std::runtime_error("offset " + std::to_string(offset) + ": " + message), offset_(offset) {}

ByteCursor::ByteCursor(std::span<const uint8_t> bytes, uint64_t begin, uint64_t end,
                       std::string context, uint64_t base_offset)
    : bytes_(bytes), pos_(begin), end_(end), context_(std::move(context)), base_(base_offset) {
  if (end_ > bytes_.size() || pos_ > end_) Fail("range past the end of the data");
}

void ByteCursor::Fail(const std::string& message) const {
  throw ReadError(FileOffset(), context_ + ": " + message);
}

const uint8_t* ByteCursor::Take(uint64_t size, const char* field) {
  if (size > remaining())
    Fail(std::string(field) + " needs " + std::to_string(size) + " bytes, " +
         std::to_string(remaining()) + " left");
  const uint8_t* p = bytes_.data() + pos_;
  pos_ += size;
  return p;
}

uint8_t ByteCursor::U8() {
  return *Take(1, "uint8");
}

uint16_t ByteCursor::U16() {
  const uint8_t* p = Take(2, "uint16");
  return static_cast<uint16_t>(p[0] | p[1] << 8);
}

uint32_t ByteCursor::U32() {
  const uint8_t* p = Take(4, "uint32");
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

uint64_t ByteCursor::U64() {
  const uint8_t* p = Take(8, "uint64");
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | p[i];
  return v;
}

std::string ByteCursor::String() {
  const uint64_t at = pos_;
  const uint32_t size = U32();
  if (size > remaining()) {
    pos_ = at;
    Fail("string length " + std::to_string(size) + " is more than the " +
         std::to_string(remaining() - 4) + " bytes left");
  }
  const uint8_t* p = Take(size, "string");
  return std::string(reinterpret_cast<const char*>(p), size);
}

std::span<const uint8_t> ByteCursor::Bytes(uint64_t size) {
  return std::span<const uint8_t>(Take(size, "bytes"), size);
}

std::map<std::string, std::string> ByteCursor::StringMap() {
  const uint32_t size = U32();
  if (size > remaining()) Fail("map length " + std::to_string(size) + " past its record");
  ByteCursor inner(bytes_, pos_, pos_ + size, context_ + " map", base_);
  pos_ += size;
  std::map<std::string, std::string> m;
  while (inner.remaining() > 0) {
    std::string k = inner.String();
    m[k] = inner.String();
  }
  return m;
}

std::map<uint16_t, uint64_t> ByteCursor::U16U64Map() {
  const uint32_t size = U32();
  if (size > remaining()) Fail("map length " + std::to_string(size) + " past its record");
  ByteCursor inner(bytes_, pos_, pos_ + size, context_ + " map", base_);
  pos_ += size;
  std::map<uint16_t, uint64_t> m;
  while (inner.remaining() > 0) {
    const uint16_t k = inner.U16();
    m[k] = inner.U64();
  }
  return m;
}

}  // namespace swima::mcap
