// .hdr pixels through the image codecs module (OpenCV imgcodecs, loaded on first use; built
// where imgcodecs was found).
#include <cstring>

#include "image/image_codecs.h"
#include "image/radiance_hdr.h"

namespace hatchlight::image {

bool decodes_radiance_hdr() { return true; }

LinearRgbImage decode_radiance_hdr(const std::string& path, std::span<const uint8_t> bytes,
                                   int max_side_px, long long max_texels) {
  const RadianceSize size = checked_radiance_size(bytes, max_side_px, max_texels);
  DecodedImage bgr;
  try {
    bgr = read_image_file(path, ImageReadMode::BgrFileDepth);
  } catch (const ImageCodecsUnavailable& error) {
    throw ImageDecodeError(std::string("Radiance .hdr pixels are read by the image codecs: ") +
                           error.what());
  } catch (const std::runtime_error&) {
    throw ImageDecodeError("corrupt or truncated Radiance pixel data");
  }
  const hl_image_pixels& in = bgr.pixels;
  if (in.channels != 3 || in.bytes_per_channel != sizeof(float) || in.width_px != size.width ||
      in.height_px != size.height) {
    throw ImageDecodeError("corrupt or truncated Radiance pixel data");
  }
  LinearRgbImage out{size.width, size.height,
                     std::vector<float>(size_t(size.width) * size_t(size.height) * 3)};
  for (int y = 0; y < size.height; ++y) {
    const uint8_t* row = in.data + size_t(y) * in.stride_bytes;
    for (int x = 0; x < size.width; ++x) {
      float bgr_texel[3];
      std::memcpy(bgr_texel, row + size_t(x) * sizeof(bgr_texel), sizeof(bgr_texel));
      float* texel = &out.rgb[(size_t(y) * size_t(size.width) + size_t(x)) * 3];
      texel[0] = bgr_texel[2];
      texel[1] = bgr_texel[1];
      texel[2] = bgr_texel[0];
    }
  }
  return out;
}

}  // namespace hatchlight::image
