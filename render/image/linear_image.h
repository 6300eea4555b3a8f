#pragma once
// Images decoded into linear light, for what lights a scene (environment probes): PNG through
// libpng (png_decode.h), Radiance .hdr through OpenCV where the build has it (radiance_hdr.h).
#include <stdexcept>
#include <vector>

namespace hatchlight::image {

struct LinearRgbImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // 3 floats a texel, rows top to bottom, linear light
};

// A file is not the image it claims to be, or one too large to decode. The message names
// what is wrong, never the path (the caller's error adds it).
class ImageDecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hatchlight::image
