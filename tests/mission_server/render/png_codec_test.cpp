#include "swima/render/png_codec.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace swima::render {
namespace {

Image Gradient(int w, int h, int channels) {
  Image image;
  image.width_px = w;
  image.height_px = h;
  image.channels = channels;
  image.pixels.resize(image.RowBytes() * static_cast<std::size_t>(h));
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      std::uint8_t* p = image.pixels.data() + row * image.RowBytes() + col * channels;
      p[0] = static_cast<std::uint8_t>(col * 7);
      p[1] = static_cast<std::uint8_t>(row * 3);
      p[2] = static_cast<std::uint8_t>((col ^ row) & 0xFF);
      if (channels == 4) p[3] = static_cast<std::uint8_t>(255 - row);
    }
  }
  return image;
}

TEST(PngCodec, RoundTripRgbaAndRgb) {
  for (int channels : {4, 3}) {
    for (bool fast : {true, false}) {
      const Image image = Gradient(37, 23, channels);
      const std::vector<std::uint8_t> png = EncodePng(image, PngOptions{fast});
      ASSERT_GE(png.size(), 8U);
      EXPECT_EQ(png[0], 0x89);
      EXPECT_EQ(png[1], 'P');
      const Image decoded = DecodePng(png, channels == 4);
      EXPECT_EQ(decoded.width_px, 37);
      EXPECT_EQ(decoded.height_px, 23);
      EXPECT_EQ(decoded.channels, channels);
      EXPECT_EQ(decoded.pixels, image.pixels) << channels << " channels, fast " << fast;
    }
  }
}

TEST(PngCodec, RowZeroIsTheFirstRowInTheFile) {
  Image image = Gradient(16, 16, 3);
  const Image decoded = DecodePng(EncodePng(image), false);
  EXPECT_EQ(decoded.Pixel(0, 5)[1], 15);  // green = row * 3
}

TEST(PngCodec, WritePngWritesADecodableFile) {
  const Image image = Gradient(20, 10, 4);
  const std::string path =
      ::testing::TempDir() + "swima_render_png_" + std::to_string(::getpid()) + ".png";
  WritePng(path, image);
  std::ifstream file(path, std::ios::binary);
  ASSERT_TRUE(file);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(file),
                                        std::istreambuf_iterator<char>()};
  EXPECT_EQ(DecodePng(bytes).pixels, image.pixels);
  std::remove(path.c_str());
  EXPECT_THROW(WritePng("/nonexistent-dir/x.png", image), std::runtime_error);
}

TEST(PngCodec, BadInputThrows) {
  Image bad = Gradient(4, 4, 4);
  bad.pixels.pop_back();
  EXPECT_THROW(EncodePng(bad), std::invalid_argument);
  bad = Gradient(4, 4, 4);
  bad.channels = 2;
  EXPECT_THROW(EncodePng(bad), std::invalid_argument);
  EXPECT_THROW(DecodePng({1, 2, 3, 4, 5}), std::runtime_error);
  EXPECT_THROW(DecodePng({}), std::runtime_error);
}

}  // namespace
}  // namespace swima::render
