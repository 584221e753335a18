// The mission log's bytes (mission_log.h describes the format): record types, sizes and the
// helpers the reader, the writer and the compaction share.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace swima::missionlog::format {

inline constexpr char kMagic[8] = {'S', 'W', 'I', 'M', 'A', 'L', 'O', 'G'};
inline constexpr size_t kPreambleBytes = 16;  // magic, version, zero

enum RecordType : uint8_t {
  kHeader = 1,
  kPose = 2,
  kTelemetry = 3,
  kSample = 4,
  kStepEnd = 5,
};

// step record payload: u64 step, f64 time, u8 end_run, u32 agents, then per agent f64 + u8
inline constexpr size_t kStepFixedBytes = 8 + 8 + 1 + 4;
inline constexpr size_t kCommandBytes = 8 + 1;

// a payload above this is a corrupt length, not a record
inline constexpr uint32_t kMaxPayloadBytes = 64u << 20;

inline uint32_t Crc32(const uint8_t* data, size_t n, uint32_t crc = 0) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

template <typename T>
inline void Put(std::vector<uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}

template <typename T>
inline T Get(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

}  // namespace swima::missionlog::format
