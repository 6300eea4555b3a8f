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

hl_image_buffer* encode_png(const hl_image_pixels* pixels, const uint8_t** bytes,
                            size_t* size_bytes, char* error, size_t error_capacity) {
  if (pixels == nullptr || bytes == nullptr || size_bytes == nullptr || pixels->data == nullptr ||
      pixels->bytes_per_channel != 1 || (pixels->channels != 1 && pixels->channels != 3)) {
    set_error(error, error_capacity, "image codecs: encode_png() takes 8-bit grey or BGR pixels");
    return nullptr;
  }
  try {
    // A view of the caller's pixels: imencode only reads them.
    const cv::Mat view(pixels->height_px, pixels->width_px, CV_8UC(pixels->channels),
                       const_cast<uint8_t*>(pixels->data), pixels->stride_bytes);
    auto* buffer = new hl_image_buffer{};
    if (!cv::imencode(".png", view, buffer->bytes)) {
      delete buffer;
      set_error(error, error_capacity, "cannot encode PNG");
      return nullptr;
    }
    *bytes = buffer->bytes.data();
    *size_bytes = buffer->bytes.size();
    return buffer;
  } catch (const std::exception& failure) {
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
                                      .encode_png = encode_png,
                                      .release = release};
  return &codecs;
}
