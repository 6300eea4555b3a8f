#pragma once
// Radiance RGBE (.hdr) files into linear RGB. The header is read here (a few text lines), so a
// file's size is known and checked before any pixel is decoded; the pixels are decoded by
// OpenCV's imgcodecs through the image codecs module (image_codecs.h), which is optional in the
// build (radiance_decode_codecs.cpp, else radiance_decode_absent.cpp).
#include <cstdint>
#include <span>
#include <string>

#include "image/linear_image.h"

namespace hatchlight::image {

struct RadianceSize {
  int width = 0;
  int height = 0;
};

// The "#?RADIANCE" (or "#?RGBE") header's resolution line, "-Y HEIGHT +X WIDTH" (the
// standard orientation; others are refused). Throws ImageDecodeError.
RadianceSize read_radiance_size(std::span<const uint8_t> bytes);

// Whether this build decodes .hdr pixels (OpenCV imgcodecs was found, so the image codecs
// module is built and shipped; whether it is installed is found when a file is read).
bool decodes_radiance_hdr();

// Checks the header in `bytes` (the file at `path`, as read) against the caps, then decodes
// the file. OpenCV reads `path` itself: its .hdr decoder takes no memory buffer (imdecode would
// copy the bytes to a temporary file first). Throws ImageDecodeError, also when this build
// reads no .hdr or the image codecs module is missing (naming the module and why).
LinearRgbImage decode_radiance_hdr(const std::string& path, std::span<const uint8_t> bytes,
                                   int max_side_px, long long max_texels);

// The size check decode_radiance_hdr makes first (shared by both builds).
RadianceSize checked_radiance_size(std::span<const uint8_t> bytes, int max_side_px,
                                   long long max_texels);

}  // namespace hatchlight::image
