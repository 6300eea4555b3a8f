// The libcamera camera plugin's C entry (camera_plugin_abi.h): the table the programs dlopen
// this module for. No exception leaves it: each is turned into the caller's error text.
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "camera_plugin_abi.h"
#include "libcamera_camera.h"

struct hl_camera_handle {
  hatchlight::camera::LibcameraCamera camera;
};

namespace {

void set_error(char* error, size_t capacity, const char* text) {
  if (error != nullptr && capacity > 0) std::snprintf(error, capacity, "%s", text);
}

hl_camera_handle* open_camera(const hl_camera_settings* settings, hl_camera_stream* stream,
                              char* error, size_t error_capacity) {
  if (settings == nullptr || stream == nullptr) {
    set_error(error, error_capacity, "libcamera plugin: open() without settings or stream");
    return nullptr;
  }
  try {
    auto* handle = new hl_camera_handle{hatchlight::camera::LibcameraCamera(*settings)};
    stream->width_px = handle->camera.width_px();
    stream->height_px = handle->camera.height_px();
    stream->wake_fd = handle->camera.wake_fd();
    stream->description = handle->camera.description().c_str();
    return handle;
  } catch (const std::exception& failure) {
    set_error(error, error_capacity, failure.what());
  } catch (...) {
    set_error(error, error_capacity, "libcamera plugin: unknown failure while opening");
  }
  return nullptr;
}

hl_camera_read_status read_frame(hl_camera_handle* handle, hl_camera_frame* frame, char* error,
                                 size_t error_capacity) {
  if (handle == nullptr || frame == nullptr) {
    set_error(error, error_capacity, "libcamera plugin: read() without a handle or frame");
    return HL_CAMERA_FAILED;
  }
  try {
    std::string why;
    const hl_camera_read_status status = handle->camera.read(*frame, why);
    if (status == HL_CAMERA_FAILED) set_error(error, error_capacity, why.c_str());
    return status;
  } catch (const std::exception& failure) {
    set_error(error, error_capacity, failure.what());
  }
  return HL_CAMERA_FAILED;
}

void close_camera(hl_camera_handle* handle) { delete handle; }

}  // namespace

extern "C" __attribute__((visibility("default"))) const hl_camera_plugin*
hatchlight_camera_plugin() {
  static const hl_camera_plugin plugin{.abi_version = HL_CAMERA_PLUGIN_ABI_VERSION,
                                       .struct_size = sizeof(hl_camera_plugin),
                                       .name = hatchlight::camera::LibcameraCamera::name().c_str(),
                                       .open = open_camera,
                                       .read = read_frame,
                                       .close = close_camera,
                                       .open_file = nullptr};  // a camera, no recordings
  return &plugin;
}
