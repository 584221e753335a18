#include "mcap/compression.h"

#include <zstd.h>

#include <stdexcept>

namespace swima::mcap {

const char* CompressionName(Compression c) {
  return c == Compression::kZstd ? "zstd" : "";
}

void Compress(Compression c, std::span<const uint8_t> in, int zstd_level,
              std::vector<uint8_t>& out) {
  if (c == Compression::kNone) {
    out.insert(out.end(), in.begin(), in.end());
    return;
  }
  const std::size_t at = out.size();
  out.resize(at + ZSTD_compressBound(in.size()));
  const std::size_t n =
      ZSTD_compress(out.data() + at, out.size() - at, in.data(), in.size(), zstd_level);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(at + n);
}

std::vector<uint8_t> Decompress(const std::string& name, std::span<const uint8_t> in,
                                uint64_t uncompressed_size) {
  if (name.empty()) {
    if (in.size() != uncompressed_size)
      throw std::runtime_error("uncompressed chunk holds " + std::to_string(in.size()) +
                               " bytes, its uncompressed_size says " +
                               std::to_string(uncompressed_size));
    return std::vector<uint8_t>(in.begin(), in.end());
  }
  if (name != "zstd")
    throw std::runtime_error("compression \"" + name + "\" is not supported (only zstd or none)");
  const unsigned long long framed = ZSTD_getFrameContentSize(in.data(), in.size());
  if (framed == ZSTD_CONTENTSIZE_ERROR) throw std::runtime_error("not a zstd frame");
  if (framed != ZSTD_CONTENTSIZE_UNKNOWN && framed != uncompressed_size)
    throw std::runtime_error("zstd frame holds " + std::to_string(framed) +
                             " bytes, uncompressed_size says " + std::to_string(uncompressed_size));
  std::vector<uint8_t> out(uncompressed_size);
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != uncompressed_size)
    throw std::runtime_error("zstd gave " + std::to_string(n) + " bytes, uncompressed_size says " +
                             std::to_string(uncompressed_size));
  return out;
}

}  // namespace swima::mcap
