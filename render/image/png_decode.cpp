#include "image/png_decode.h"

#include <png.h>

#include <string>
#include <vector>

namespace hatchlight::image {
namespace {

std::string size_text(long long width, long long height) {
  return std::to_string(width) + " x " + std::to_string(height) + " px";
}

// png_image's storage, freed on every path out.
struct PngImageReader {
  png_image image{};
  PngImageReader() { image.version = PNG_IMAGE_VERSION; }
  ~PngImageReader() { png_image_free(&image); }
  PngImageReader(const PngImageReader&) = delete;
  PngImageReader& operator=(const PngImageReader&) = delete;
};

}  // namespace

LinearRgbImage decode_png_linear(std::span<const uint8_t> bytes, int max_side_px,
                                 long long max_texels) {
  PngImageReader reader;
  png_image& image = reader.image;
  if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0) {
    throw ImageDecodeError(std::string("not a readable PNG file (") + image.message + ")");
  }
  const long long width = image.width, height = image.height;
  if (width > max_side_px || height > max_side_px || width * height > max_texels) {
    throw ImageDecodeError(size_text(width, height) + "; at most " + std::to_string(max_side_px) +
                           " px a side and " + std::to_string(max_texels) + " texels");
  }
  // 16-bit linear out; a 16-bit file without gAMA or sRGB is taken as sRGB-encoded too.
  image.format = PNG_FORMAT_LINEAR_RGB;
  image.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
  std::vector<png_uint_16> linear(PNG_IMAGE_SIZE(image) / sizeof(png_uint_16));
  if (png_image_finish_read(&image, nullptr, linear.data(), 0, nullptr) == 0) {
    throw ImageDecodeError(std::string("corrupt or truncated PNG data (") + image.message + ")");
  }
  LinearRgbImage out{int(width), int(height), std::vector<float>(linear.size())};
  for (size_t i = 0; i < linear.size(); ++i) out.rgb[i] = float(linear[i]) / 65535.0f;
  return out;
}

}  // namespace hatchlight::image
