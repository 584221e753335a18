#include "swima/render/jpeg_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "swima/render/renderer.h"
#include "test_scenes.h"

namespace swima::render {
namespace {

double MeanAbsError(const Image& rgb, const Image& rgba) {
  double sum = 0.0;
  const std::size_t n = static_cast<std::size_t>(rgb.width_px) * rgb.height_px;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) sum += std::abs(rgb.pixels[3 * i + c] - rgba.pixels[4 * i + c]);
  }
  return sum / (3.0 * static_cast<double>(n));
}

TEST(JpegCodec, EncodesARenderedFrame) {
  if (!JpegAvailable()) GTEST_SKIP() << "built without libturbojpeg";
  Renderer renderer;
  const Image& frame = renderer.Render(testing::GridScene(100, 10.0, 7.5));
  const std::vector<std::uint8_t> jpeg = EncodeJpeg(frame, 80);
  ASSERT_GT(jpeg.size(), 2U);
  EXPECT_EQ(jpeg[0], 0xFF);  // SOI marker
  EXPECT_EQ(jpeg[1], 0xD8);
  const Image decoded = DecodeJpeg(jpeg);
  ASSERT_EQ(decoded.width_px, 1280);
  ASSERT_EQ(decoded.height_px, 720);
  EXPECT_LT(MeanAbsError(decoded, frame), 6.0);
  // lower quality, smaller file
  EXPECT_LT(EncodeJpeg(frame, 30).size(), jpeg.size());
  // RGB input gives the same picture
  EXPECT_LT(MeanAbsError(DecodeJpeg(EncodeJpeg(ToRgb(frame), 80)), frame), 6.0);
}

TEST(JpegCodec, BadInputThrows) {
  if (!JpegAvailable()) GTEST_SKIP() << "built without libturbojpeg";
  Image image;
  image.width_px = image.height_px = 16;
  image.pixels.assign(16 * 16 * 4, 128);
  EXPECT_THROW(EncodeJpeg(image, 0), std::invalid_argument);
  EXPECT_THROW(EncodeJpeg(image, 101), std::invalid_argument);
  image.pixels.resize(10);
  EXPECT_THROW(EncodeJpeg(image, 80), std::invalid_argument);
  EXPECT_THROW(DecodeJpeg({0x00, 0x01, 0x02}), std::runtime_error);
}

}  // namespace
}  // namespace swima::render
