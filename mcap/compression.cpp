#include "mcap/compression.h"

#include <zstd.h>

#include <algorithm>
#include <memory>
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

namespace {

struct DStreamFree {
  void operator()(ZSTD_DStream* d) const noexcept { ZSTD_freeDStream(d); }
};

// Streams the frames of `in` into a buffer that grows only as bytes come out (a few bytes of
// header can declare a gigabyte, and a frame need not declare its size at all), refusing
// output past `uncompressed_size` and input that ends inside a frame.
std::vector<uint8_t> DecompressZstd(std::span<const uint8_t> in, uint64_t uncompressed_size) {
  constexpr uint64_t kFirstBufferBytes = uint64_t{1} << 16;
  std::unique_ptr<ZSTD_DStream, DStreamFree> ds(ZSTD_createDStream());
  if (!ds) throw std::runtime_error("zstd: out of memory");
  std::vector<uint8_t> out;
  ZSTD_inBuffer src{in.data(), in.size(), 0};
  std::size_t produced = 0, pending = 1;  // pending: what ZSTD_decompressStream last returned
  while (src.pos < src.size || pending != 0) {
    if (produced == out.size()) {  // room for one byte past the limit, to see an overrun
      const uint64_t grown = std::max<uint64_t>(kFirstBufferBytes, 2 * out.size());
      out.resize(static_cast<std::size_t>(std::min(grown, uncompressed_size + 1)));
    }
    ZSTD_outBuffer dst{out.data(), out.size(), produced};
    const std::size_t in_before = src.pos;
    pending = ZSTD_decompressStream(ds.get(), &dst, &src);
    if (ZSTD_isError(pending))
      throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(pending));
    const bool progress = dst.pos > produced || src.pos > in_before;
    produced = dst.pos;
    if (produced > uncompressed_size)
      throw std::runtime_error("zstd gives more than the " + std::to_string(uncompressed_size) +
                               " bytes uncompressed_size says");
    if (!progress)  // with room to write: all input taken and the frame not complete
      throw std::runtime_error("zstd frame cut short (" + std::to_string(produced) + " of " +
                               std::to_string(uncompressed_size) + " bytes)");
  }
  if (produced != uncompressed_size)
    throw std::runtime_error("zstd gave " + std::to_string(produced) +
                             " bytes, uncompressed_size says " + std::to_string(uncompressed_size));
  out.resize(produced);
  return out;
}

}  // namespace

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
  return DecompressZstd(in, uncompressed_size);
}

}  // namespace swima::mcap
