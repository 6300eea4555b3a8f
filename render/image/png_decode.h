#pragma once
// PNG files (8 or 16 bits, grey, palette or RGB, alpha dropped) into linear RGB: libpng decodes
// the file's transfer curve (sRGB where the file names none, 16-bit files included).
#include <cstdint>
#include <span>

#include "image/linear_image.h"

namespace hatchlight::image {

// The header is read first: an image wider or taller than max_side_px, or with more than
// max_texels texels, is refused before its pixels are decoded. Throws ImageDecodeError.
LinearRgbImage decode_png_linear(std::span<const uint8_t> bytes, int max_side_px,
                                 long long max_texels);

}  // namespace hatchlight::image
