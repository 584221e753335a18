#include "swima/render/jpeg_codec.h"

#include <stdexcept>
#include <string>

#if SWIMA_RENDER_HAVE_TURBOJPEG
#include <turbojpeg.h>
#endif

namespace swima::render {

#if SWIMA_RENDER_HAVE_TURBOJPEG

namespace {

struct TjHandle {
  tjhandle handle;
  ~TjHandle() {
    if (handle != nullptr) tjDestroy(handle);
  }
};

std::string TjError(tjhandle handle) {
  return tjGetErrorStr2(handle);
}

}  // namespace

bool JpegAvailable() {
  return true;
}

std::vector<std::uint8_t> EncodeJpeg(const Image& image, int quality) {
  ValidateImage(image, "EncodeJpeg");
  if (quality < 1 || quality > 100) {
    throw std::invalid_argument("EncodeJpeg: quality " + std::to_string(quality) +
                                " is outside 1..100");
  }
  TjHandle tj{tjInitCompress()};
  if (tj.handle == nullptr) throw std::runtime_error("EncodeJpeg: tjInitCompress failed");
  unsigned char* jpeg = nullptr;
  unsigned long jpeg_bytes = 0;  // NOLINT(runtime/int): TurboJPEG's type
  const int format = image.channels == 4 ? TJPF_RGBA : TJPF_RGB;
  if (tjCompress2(tj.handle, image.pixels.data(), image.width_px,
                  static_cast<int>(image.RowBytes()), image.height_px, format, &jpeg, &jpeg_bytes,
                  TJSAMP_420, quality, TJFLAG_FASTDCT) != 0) {
    const std::string message = TjError(tj.handle);
    tjFree(jpeg);
    throw std::runtime_error("EncodeJpeg: " + message);
  }
  std::vector<std::uint8_t> out(jpeg, jpeg + jpeg_bytes);
  tjFree(jpeg);
  return out;
}

Image DecodeJpeg(const std::vector<std::uint8_t>& jpeg) {
  TjHandle tj{tjInitDecompress()};
  if (tj.handle == nullptr) throw std::runtime_error("DecodeJpeg: tjInitDecompress failed");
  int width = 0;
  int height = 0;
  int subsampling = 0;
  int colourspace = 0;
  if (tjDecompressHeader3(tj.handle, jpeg.data(), static_cast<unsigned long>(jpeg.size()), &width,
                          &height, &subsampling, &colourspace) != 0) {
    throw std::runtime_error("DecodeJpeg: " + TjError(tj.handle));
  }
  Image image;
  image.width_px = width;
  image.height_px = height;
  image.channels = 3;
  image.pixels.resize(image.RowBytes() * static_cast<std::size_t>(height));
  if (tjDecompress2(tj.handle, jpeg.data(), static_cast<unsigned long>(jpeg.size()),
                    image.pixels.data(), width, static_cast<int>(image.RowBytes()), height,
                    TJPF_RGB, 0) != 0) {
    throw std::runtime_error("DecodeJpeg: " + TjError(tj.handle));
  }
  return image;
}

#else

bool JpegAvailable() {
  return false;
}

std::vector<std::uint8_t> EncodeJpeg(const Image&, int) {
  throw std::runtime_error("EncodeJpeg: swima_render was built without libturbojpeg");
}

Image DecodeJpeg(const std::vector<std::uint8_t>&) {
  throw std::runtime_error("DecodeJpeg: swima_render was built without libturbojpeg");
}

#endif

}  // namespace swima::render
