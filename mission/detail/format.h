// Internal to swima_mission: number formatting for messages.
#pragma once

#include <cstdio>
#include <string>

namespace swima::mission::detail {

// "2.5" rather than "2.500000"; six significant digits.
inline std::string FormatNumber(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

}  // namespace swima::mission::detail
