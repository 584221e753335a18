// Chunk compression: MCAP's "zstd" (a Zstandard frame) or "" (none).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace swima::mcap {

enum class Compression { kNone, kZstd };

// The chunk's `compression` field: "" or "zstd".
const char* CompressionName(Compression c);

// Appends the compressed `in` to `out`. Throws std::runtime_error if zstd fails.
void Compress(Compression c, std::span<const uint8_t> in, int zstd_level,
              std::vector<uint8_t>& out);

// Decompresses `in` compressed with `name` into exactly `uncompressed_size` bytes. Throws
// std::runtime_error for an unknown name, a corrupt frame or a size other than the one declared.
std::vector<uint8_t> Decompress(const std::string& name, std::span<const uint8_t> in,
                                uint64_t uncompressed_size);

}  // namespace swima::mcap
