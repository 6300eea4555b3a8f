// Built where OpenCV imgcodecs was not found: the header is still checked, the pixels are not
// read.
#include "image/radiance_hdr.h"

namespace hatchlight::image {

bool decodes_radiance_hdr() { return false; }

LinearRgbImage decode_radiance_hdr(const std::string&, std::span<const uint8_t> bytes,
                                   int max_side_px, long long max_texels) {
  checked_radiance_size(bytes, max_side_px, max_texels);
  throw ImageDecodeError(
      "this build reads no .hdr (OpenCV imgcodecs was not found when it was built; use a PNG "
      "probe or install libopencv-imgcodecs-dev and rebuild)");
}

}  // namespace hatchlight::image
