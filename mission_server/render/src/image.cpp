#include "swima/render/image.h"

#include <stdexcept>
#include <string>

namespace swima::render {

void ValidateFrameSize(int width_px, int height_px, const char* where) {
  auto bad = [](int side) { return side < kMinFrameSidePx || side > kMaxFrameSidePx; };
  if (bad(width_px) || bad(height_px)) {
    throw std::invalid_argument(std::string(where) + ": frame size " + std::to_string(width_px) +
                                " x " + std::to_string(height_px) + " px is outside " +
                                std::to_string(kMinFrameSidePx) + ".." +
                                std::to_string(kMaxFrameSidePx) + " on a side");
  }
}

void ValidateImage(const Image& image, const char* where) {
  if (image.width_px <= 0 || image.height_px <= 0) {
    throw std::invalid_argument(std::string(where) + ": image size " +
                                std::to_string(image.width_px) + " x " +
                                std::to_string(image.height_px) + " is empty");
  }
  if (image.channels != 3 && image.channels != 4) {
    throw std::invalid_argument(std::string(where) + ": image has " +
                                std::to_string(image.channels) + " channels, want 3 or 4");
  }
  const std::size_t want = image.RowBytes() * static_cast<std::size_t>(image.height_px);
  if (image.pixels.size() != want) {
    throw std::invalid_argument(std::string(where) + ": image holds " +
                                std::to_string(image.pixels.size()) + " bytes, its size needs " +
                                std::to_string(want));
  }
}

Image ToRgb(const Image& image) {
  ValidateImage(image, "ToRgb");
  if (image.channels == 3) return image;
  Image out;
  out.width_px = image.width_px;
  out.height_px = image.height_px;
  out.channels = 3;
  const std::size_t n = static_cast<std::size_t>(image.width_px) * image.height_px;
  out.pixels.resize(n * 3);
  const std::uint8_t* src = image.pixels.data();
  std::uint8_t* dst = out.pixels.data();
  for (std::size_t i = 0; i < n; ++i) {
    dst[3 * i + 0] = src[4 * i + 0];
    dst[3 * i + 1] = src[4 * i + 1];
    dst[3 * i + 2] = src[4 * i + 2];
  }
  return out;
}

}  // namespace swima::render
