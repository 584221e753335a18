// PNG in memory and on disk through libpng's simplified API.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swima/render/image.h"

namespace swima::render {

struct PngOptions {
  // libpng's PNG_IMAGE_FLAG_FAST: a faster zlib setting and simpler filters, larger files.
  bool fast = true;
};

// Encodes an RGB or RGBA image. Throws std::invalid_argument for a malformed image and
// std::runtime_error when libpng fails.
std::vector<std::uint8_t> EncodePng(const Image& image, const PngOptions& options = {});

// Decodes a PNG into RGBA (channels = 4) or, with want_alpha = false, RGB. Throws
// std::runtime_error with libpng's message for data that is not a readable PNG.
Image DecodePng(const std::vector<std::uint8_t>& png, bool want_alpha = true);

// Encodes and writes to `path`; throws std::runtime_error naming the path on I/O failure.
void WritePng(const std::string& path, const Image& image, const PngOptions& options = {});

}  // namespace swima::render
