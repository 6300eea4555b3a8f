#include "scene/picture_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <span>

#include "control/util/input_file.h"
#include "image/linear_image.h"
#include "image/png_decode.h"
#include "scene/radiance_probe.h"

namespace hatchlight::scene {
namespace {

std::span<const std::uint8_t> as_bytes(const std::string& text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

}  // namespace

bool names_picture_file(std::string_view written) {
  std::string lower(written.size() >= 4 ? written.substr(written.size() - 4) : written);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return lower == ".png";
}

control::Result<std::shared_ptr<const Picture>, std::string> read_sprite_alpha(
    const std::string& path) {
  auto bytes = util::read_input_file(path, kMaxPictureFileBytes, "a picture");
  if (!bytes) return bytes.error().message;
  try {
    const image::AlphaImage image =
        image::decode_png_alpha(as_bytes(bytes.value()), kMaxPictureSidePx, kMaxPictureTexels);
    auto picture = std::make_shared<Picture>();
    picture->width_px = image.width;
    picture->height_px = image.height;
    picture->texels.resize(image.alpha.size());
    const std::size_t row = std::size_t(image.width);
    for (int y = 0; y < image.height; ++y) {
      std::copy_n(image.alpha.begin() + std::ptrdiff_t(row * std::size_t(image.height - 1 - y)),
                  row, picture->texels.begin() + std::ptrdiff_t(row * std::size_t(y)));
    }
    return std::shared_ptr<const Picture>(std::move(picture));
  } catch (const image::ImageDecodeError& error) {
    return std::string(error.what());
  }
}

control::Result<std::shared_ptr<const Picture>, std::string> read_gobo_luminance(
    const std::string& path) {
  auto bytes = util::read_input_file(path, kMaxPictureFileBytes, "a picture");
  if (!bytes) return bytes.error().message;
  try {
    const image::LinearRgbImage image =
        image::decode_png_linear(as_bytes(bytes.value()), kMaxPictureSidePx, kMaxPictureTexels);
    auto picture = std::make_shared<Picture>();
    picture->width_px = image.width;
    picture->height_px = image.height;
    picture->texels.resize(std::size_t(image.width) * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const float* rgb =
            &image.rgb[(std::size_t(image.height - 1 - y) * std::size_t(image.width) + x) * 3];
        const float luminance = radiance_luminance(glm::vec3(rgb[0], rgb[1], rgb[2]));
        picture->texels[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] =
            std::uint8_t(std::lround(std::clamp(luminance, 0.0f, 1.0f) * 255.0f));
      }
    }
    return std::shared_ptr<const Picture>(std::move(picture));
  } catch (const image::ImageDecodeError& error) {
    return std::string(error.what());
  }
}

bool picture_covers(const Picture& picture, const glm::vec2& uv) {
  // NEAREST with CLAMP_TO_EDGE: texel floor(uv * size), clamped.
  const int x =
      std::clamp(int(std::floor(uv.x * float(picture.width_px))), 0, picture.width_px - 1);
  const int y =
      std::clamp(int(std::floor(uv.y * float(picture.height_px))), 0, picture.height_px - 1);
  return picture.texels[std::size_t(y) * std::size_t(picture.width_px) + std::size_t(x)] >= 128;
}

}  // namespace hatchlight::scene
