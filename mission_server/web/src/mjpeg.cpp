#include "mjpeg.h"

#include <cstdio>

namespace swima::web::detail {

std::string MjpegPartHeader(std::size_t jpeg_bytes, double sim_time_s, std::uint64_t sequence) {
  char text[256];
  const int n = std::snprintf(text, sizeof text,
                              "--%s\r\nContent-Type: image/jpeg\r\nContent-Length: %zu\r\n"
                              "X-Sim-Time-S: %.3f\r\nX-Frame-Sequence: %llu\r\n\r\n",
                              kMjpegBoundary, jpeg_bytes, sim_time_s,
                              static_cast<unsigned long long>(sequence));  // NOLINT(runtime/int)
  return std::string(text, static_cast<std::size_t>(n));
}

}  // namespace swima::web::detail
