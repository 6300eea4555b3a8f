#pragma once
// The image codecs module (image_codecs_abi.h: hatchlight-image-codecs.so, OpenCV imgcodecs)
// loaded on first use, so a renderer that reads no .hdr probe and no photo never maps imgcodecs
// and what it pulls in. Found like the camera plugins: $HATCHLIGHT_IMAGE_CODECS_MODULE when set
// (a test's or the build tree's module), else the installed HATCHLIGHT_MODULE_DIR.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image_codecs_abi.h"

namespace hatchlight::image {

// The module cannot be used: `what()` names its file and why (not installed, another ABI, a
// library it needs missing).
class ImageCodecsUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// $HATCHLIGHT_IMAGE_CODECS_MODULE, else HATCHLIGHT_MODULE_DIR/hatchlight-image-codecs.so
// (/usr/lib/<multiarch>/hatchlight, beside the camera plugins).
std::string image_codecs_path();

enum class ImageReadMode { Bgr8, Grey8, BgrFileDepth };

// Decoded pixels, held by the module until this is destroyed.
struct DecodedImage {
  hl_image_pixels pixels = {};
  std::shared_ptr<hl_image_buffer> holder;  // releases the module's buffer
};

// The file at `path`, decoded. Throws ImageCodecsUnavailable (no usable module) or
// std::runtime_error with the module's reason (not an image it reads, corrupt); neither repeats
// `path`, which the caller's error names.
DecodedImage read_image_file(const std::string& path, ImageReadMode mode);

}  // namespace hatchlight::image
