// CRC-32 as MCAP uses it (the zlib/PNG CRC: reflected polynomial 0xEDB88320, initial value and
// final xor 0xFFFFFFFF), computed incrementally over a file as it is written or read.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swima::mcap {

class Crc32 {
 public:
  void Update(const void* data, std::size_t size) noexcept;
  uint32_t Value() const noexcept { return state_ ^ 0xFFFFFFFFu; }

 private:
  uint32_t state_ = 0xFFFFFFFFu;
};

// The CRC-32 of one buffer.
uint32_t ComputeCrc32(const void* data, std::size_t size) noexcept;

}  // namespace swima::mcap
