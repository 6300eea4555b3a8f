#pragma once
// PNG files (8 or 16 bits, grey, palette or RGB, alpha dropped) into linear RGB: libpng decodes
// the file's transfer curve (sRGB where the file names none, 16-bit files included).
#include <cstdint>
#include <span>
#include <vector>

#include "image/linear_image.h"

namespace hatchlight::image {

// A PNG's alpha alone (opaque where it has none), 8 bits, rows top to bottom: a sprite's
// cut-out. Same limits and errors as below.
struct AlphaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> alpha;
};
AlphaImage decode_png_alpha(std::span<const uint8_t> bytes, int max_side_px, long long max_texels);

// The header is read first: an image wider or taller than max_side_px, or with more than
// max_texels texels, is refused before its pixels are decoded. Throws ImageDecodeError.
LinearRgbImage decode_png_linear(std::span<const uint8_t> bytes, int max_side_px,
                                 long long max_texels);

}  // namespace hatchlight::image
