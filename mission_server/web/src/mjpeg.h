// The MJPEG stream's framing: multipart/x-mixed-replace, one JPEG per part.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace swima::web::detail {

inline constexpr const char* kMjpegBoundary = "swimaframe";
inline constexpr const char* kMjpegContentType = "multipart/x-mixed-replace; boundary=swimaframe";

// "--swimaframe\r\nContent-Type: image/jpeg\r\nContent-Length: N\r\nX-Sim-Time-S: t\r\n
// X-Frame-Sequence: s\r\n\r\n"; the JPEG bytes and "\r\n" follow.
std::string MjpegPartHeader(std::size_t jpeg_bytes, double sim_time_s, std::uint64_t sequence);

}  // namespace swima::web::detail
