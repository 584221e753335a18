// JPEG in memory through libjpeg-turbo's TurboJPEG API, for MJPEG streaming.
#pragma once

#include <cstdint>
#include <vector>

#include "swima/render/image.h"

namespace swima::render {

// False when the library was built without libturbojpeg; EncodeJpeg/DecodeJpeg then throw
// std::runtime_error.
bool JpegAvailable();

// Encodes an RGB or RGBA image (alpha ignored), 4:2:0 chroma, quality 1..100 (else
// std::invalid_argument).
std::vector<std::uint8_t> EncodeJpeg(const Image& image, int quality = 80);

// Decodes a JPEG into RGB (channels = 3). Throws std::runtime_error for bad data.
Image DecodeJpeg(const std::vector<std::uint8_t>& jpeg);

}  // namespace swima::render
