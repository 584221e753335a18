// A frame in memory: 8-bit RGB or RGBA, rows top to bottom, no padding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swima::render {

inline constexpr int kMinFrameSidePx = 16;
inline constexpr int kMaxFrameSidePx = 8192;

// Throws std::invalid_argument naming `where` unless both sides are in 16..8192.
void ValidateFrameSize(int width_px, int height_px, const char* where);

struct Image {
  int width_px = 0;
  int height_px = 0;
  int channels = 4;                  // 3 (RGB) or 4 (RGBA)
  std::vector<std::uint8_t> pixels;  // width_px * height_px * channels bytes, row 0 = top

  std::size_t RowBytes() const { return static_cast<std::size_t>(width_px) * channels; }
  const std::uint8_t* Pixel(int col, int row) const {
    return pixels.data() + static_cast<std::size_t>(row) * RowBytes() +
           static_cast<std::size_t>(col) * channels;
  }
};

// Throws std::invalid_argument unless the image's sizes, channel count and byte count agree.
void ValidateImage(const Image& image, const char* where);

// A copy without the alpha channel (an RGB image is copied as is).
Image ToRgb(const Image& image);

}  // namespace swima::render
