#include "swima/render/png_codec.h"

#include <png.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace swima::render {
namespace {

// libpng's simplified API keeps its error handling (setjmp) inside libpng: no longjmp
// crosses C++ frames here. The png_image must be freed on every path.
struct PngImageGuard {
  png_image* image;
  ~PngImageGuard() { png_image_free(image); }
};

}  // namespace

std::vector<std::uint8_t> EncodePng(const Image& image, const PngOptions& options) {
  ValidateImage(image, "EncodePng");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width_px);
  png.height = static_cast<png_uint_32>(image.height_px);
  png.format = image.channels == 4 ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  png.flags = options.fast ? PNG_IMAGE_FLAG_FAST : 0U;
  PngImageGuard guard{&png};
  const auto stride = static_cast<png_int_32>(image.RowBytes());

  // first ask for the size, then write into a buffer of that size
  png_alloc_size_t bytes = 0;
  if (!png_image_write_to_memory(&png, nullptr, &bytes, 0, image.pixels.data(), stride, nullptr)) {
    throw std::runtime_error(std::string("EncodePng: libpng: ") + png.message);
  }
  std::vector<std::uint8_t> out(bytes);
  if (!png_image_write_to_memory(&png, out.data(), &bytes, 0, image.pixels.data(), stride,
                                 nullptr)) {
    throw std::runtime_error(std::string("EncodePng: libpng: ") + png.message);
  }
  out.resize(bytes);
  return out;
}

Image DecodePng(const std::vector<std::uint8_t>& data, bool want_alpha) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  PngImageGuard guard{&png};
  if (!png_image_begin_read_from_memory(&png, data.data(), data.size())) {
    throw std::runtime_error(std::string("DecodePng: libpng: ") + png.message);
  }
  png.format = want_alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  Image image;
  image.width_px = static_cast<int>(png.width);
  image.height_px = static_cast<int>(png.height);
  image.channels = want_alpha ? 4 : 3;
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(),
                             static_cast<png_int_32>(image.RowBytes()), nullptr)) {
    throw std::runtime_error(std::string("DecodePng: libpng: ") + png.message);
  }
  return image;
}

void WritePng(const std::string& path, const Image& image, const PngOptions& options) {
  const std::vector<std::uint8_t> png = EncodePng(image, options);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw std::runtime_error("WritePng: cannot open '" + path + "' for writing");
  file.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  file.close();
  if (!file) throw std::runtime_error("WritePng: writing '" + path + "' failed");
}

}  // namespace swima::render
