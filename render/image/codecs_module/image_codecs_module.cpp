// hatchlight-image-codecs.so's C entry (image_codecs_abi.h): OpenCV imgcodecs behind the
// module boundary, so only a process that reads such a file maps imgcodecs. No exception leaves
// it: each is turned into the caller's error text.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "image/image_codecs_abi.h"

struct hl_image_buffer {
  cv::Mat pixels;
  std::vector<uchar> bytes;
};

namespace {

void set_error(char* error, size_t capacity, const std::string& text) {
  if (error != nullptr && capacity > 0) std::snprintf(error, capacity, "%s", text.c_str());
}

int imread_flags(hl_image_read_mode mode) {
  switch (mode) {
    case HL_IMAGE_READ_GREY8:
      return cv::IMREAD_GRAYSCALE;
    case HL_IMAGE_READ_BGR_DEPTH:
      return cv::IMREAD_ANYDEPTH | cv::IMREAD_COLOR;
    case HL_IMAGE_READ_BGR8:
    default:
      return cv::IMREAD_COLOR;
  }
}

hl_image_buffer* read_file(const char* path, hl_image_read_mode mode, hl_image_pixels* pixels,
                           char* error, size_t error_capacity) {
  if (path == nullptr || pixels == nullptr) {
    set_error(error, error_capacity, "image codecs: read_file() without a path or pixels");
    return nullptr;
  }
  try {
    cv::Mat image = cv::imread(path, imread_flags(mode));
    if (image.empty()) {
      set_error(error, error_capacity,
                "not a readable image (empty, corrupt or of a format "
                "OpenCV imgcodecs does not read)");
      return nullptr;
    }
    auto* buffer = new hl_image_buffer{std::move(image), {}};
    const cv::Mat& held = buffer->pixels;
    *pixels = hl_image_pixels{.width_px = held.cols,
                              .height_px = held.rows,
                              .channels = held.channels(),
                              .bytes_per_channel = static_cast<int32_t>(held.elemSize1()),
                              .stride_bytes = held.step[0],
                              .data = held.data};
    return buffer;
  } catch (const std::exception& failure) {  // cv::Exception: a decoder refusing the file
    set_error(error, error_capacity, failure.what());
  }
  return nullptr;
}

void release(hl_image_buffer* buffer) { delete buffer; }

}  // namespace

extern "C" __attribute__((visibility("default"))) const hl_image_codecs* hatchlight_image_codecs() {
  static const hl_image_codecs codecs{.abi_version = HL_IMAGE_CODECS_ABI_VERSION,
                                      .struct_size = sizeof(hl_image_codecs),
                                      .name = "OpenCV " CV_VERSION " imgcodecs",
                                      .read_file = read_file,
                                      .release = release};
  return &codecs;
}
