// Internal to swima_mission: number formatting for messages.
#pragma once

#include <cstdio>
#include <string>

#include "geom/polygon.h"

namespace swima::mission::detail {

// "2.5" rather than "2.500000"; six significant digits.
inline std::string FormatNumber(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

// "(0.5, 1.25)".
inline std::string FormatPoint(geom::Vec2 p) {
  std::string out = "(";
  out += FormatNumber(p.x);
  out += ", ";
  out += FormatNumber(p.y);
  out += ")";
  return out;
}

}  // namespace swima::mission::detail
