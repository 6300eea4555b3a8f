// The file camera plugin's C entry (camera_plugin_abi.h): a recording (video file or image
// sequence) played as a camera through OpenCV's videoio, in a module of its own so the programs
// map videoio and its codecs only when a [camera] or a mixed-reality plate is a file. No
// exception leaves it: each is turned into the caller's error text.
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core/version.hpp>

#include "camera/camera_plugin_abi.h"
#include "video_file_source.h"

struct hl_camera_handle {
  std::unique_ptr<hatchlight::camera::VideoFileSource> source;
};

namespace {

void set_error(char* error, size_t capacity, const std::string& text) {
  if (error != nullptr && capacity > 0) std::snprintf(error, capacity, "%s", text.c_str());
}

hl_camera_handle* open_file(const hl_camera_file_settings* settings, hl_camera_stream* stream,
                            char* error, size_t error_capacity) {
  if (settings == nullptr || settings->path == nullptr || stream == nullptr) {
    set_error(error, error_capacity, "file camera plugin: open_file() without a path or stream");
    return nullptr;
  }
  try {
    const std::optional<double> rate =
        settings->frames_per_s > 0.0 ? std::optional<double>(settings->frames_per_s) : std::nullopt;
    auto handle = std::make_unique<hl_camera_handle>();
    handle->source = std::make_unique<hatchlight::camera::VideoFileSource>(settings->path, rate,
                                                                           settings->loop != 0);
    stream->width_px = handle->source->frame_size().width;
    stream->height_px = handle->source->frame_size().height;
    stream->wake_fd = handle->source->fd();
    stream->description = handle->source->description().c_str();
    return handle.release();
  } catch (const std::exception& failure) {
    set_error(error, error_capacity, failure.what());
  } catch (...) {
    set_error(error, error_capacity, std::string(settings->path) + ": unknown failure opening it");
  }
  return nullptr;
}

// The frame's rows into the caller's buffer, which the stream's size (the first frame's) made:
// a frame of another size or type (an image sequence of mixed sizes) is refused.
hl_camera_read_status copy_frame(const cv::Mat& bgr,
                                 const hatchlight::camera::VideoFileSource& source,
                                 hl_camera_frame* frame, char* error, size_t error_capacity) {
  const cv::Size size = source.frame_size();
  const size_t row_bytes = static_cast<size_t>(size.width) * 3;
  if (bgr.type() != CV_8UC3 || bgr.size() != size) {
    set_error(error, error_capacity,
              source.description() + ": a " + std::to_string(bgr.cols) + "x" +
                  std::to_string(bgr.rows) + " frame (type " + std::to_string(bgr.type()) +
                  ") in a recording of " + std::to_string(size.width) + "x" +
                  std::to_string(size.height) + " 8-bit BGR");
    return HL_CAMERA_FAILED;
  }
  if (frame->bgr == nullptr || frame->stride_bytes < row_bytes ||
      frame->capacity_bytes <
          frame->stride_bytes * static_cast<size_t>(size.height - 1) + row_bytes) {
    set_error(error, error_capacity, source.description() + ": the caller's buffer is too small");
    return HL_CAMERA_FAILED;
  }
  for (int row = 0; row < bgr.rows; ++row) {
    std::memcpy(frame->bgr + static_cast<size_t>(row) * frame->stride_bytes, bgr.ptr(row),
                row_bytes);
  }
  return HL_CAMERA_FRAME;
}

hl_camera_read_status read_frame(hl_camera_handle* handle, hl_camera_frame* frame, char* error,
                                 size_t error_capacity) {
  if (handle == nullptr || frame == nullptr) {
    set_error(error, error_capacity, "file camera plugin: read() without a handle or frame");
    return HL_CAMERA_FAILED;
  }
  using hatchlight::camera::FrameRead;
  try {
    const FrameRead read = handle->source->read();
    switch (read.status) {
      case FrameRead::Status::Frame:
        frame->t_ns = read.frame.t_ns;
        return copy_frame(read.frame.bgr, *handle->source, frame, error, error_capacity);
      case FrameRead::Status::NotReady:
        return HL_CAMERA_NOT_READY;
      case FrameRead::Status::Ended:
        set_error(error, error_capacity, read.error);
        return HL_CAMERA_ENDED;
      case FrameRead::Status::Failed:
        break;
    }
    set_error(error, error_capacity, read.error);
  } catch (const std::exception& failure) {
    set_error(error, error_capacity, failure.what());
  }
  return HL_CAMERA_FAILED;
}

void close_file(hl_camera_handle* handle) { delete handle; }

}  // namespace

extern "C" __attribute__((visibility("default"))) const hl_camera_plugin*
hatchlight_camera_plugin() {
  static const hl_camera_plugin plugin{.abi_version = HL_CAMERA_PLUGIN_ABI_VERSION,
                                       .struct_size = sizeof(hl_camera_plugin),
                                       .name = "file (OpenCV " CV_VERSION " videoio)",
                                       .open = nullptr,
                                       .read = read_frame,
                                       .close = close_file,
                                       .open_file = open_file};
  return &plugin;
}
