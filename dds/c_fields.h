// Helpers for the C fields of the generated types: strings are `char*`, byte sequences are
// dds_sequence_octet. Writing borrows caller storage; reading views the Sample's storage.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dds/topic_traits.h"  // dds_sequence_octet comes with the generated types

namespace swima::dds {

// For writing: point a string field at `text` (keep `text` alive until Write() returns).
//   std::string phase = "survey"; status.phase = BorrowString(phase);
inline char* BorrowString(std::string& text) noexcept {
  return text.data();
}

// For writing: point an octet sequence at `bytes` without copying; Cyclone never frees it.
inline dds_sequence_octet BorrowOctets(std::vector<uint8_t>& bytes) noexcept {
  dds_sequence_octet seq{};
  seq._maximum = static_cast<uint32_t>(bytes.size());
  seq._length = static_cast<uint32_t>(bytes.size());
  seq._buffer = bytes.data();
  seq._release = false;
  return seq;
}

// For reading: a null string field reads as "".
inline std::string_view ViewString(const char* text) noexcept {
  return text != nullptr ? std::string_view(text) : std::string_view();
}

inline std::span<const uint8_t> ViewOctets(const dds_sequence_octet& seq) noexcept {
  return {seq._buffer, seq._length};
}

}  // namespace swima::dds
