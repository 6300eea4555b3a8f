/* A camera plugin the tests build (plain C, to prove the ABI is): synthetic frames of a known
 * pattern, always ready. FAKE_ABI_VERSION builds it claiming another ABI; FAKE_NO_ENTRY without
 * the entry symbol. fake_camera_plugin_live_handles() lets a test see that close() ran. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include "camera/camera_plugin_abi.h"

#ifndef FAKE_ABI_VERSION
#define FAKE_ABI_VERSION HL_CAMERA_PLUGIN_ABI_VERSION
#endif

struct hl_camera_handle {
  int wake_fd;
  int32_t width_px;
  int32_t height_px;
  int64_t frames;
};

static int live_handles = 0;

__attribute__((visibility("default"))) int fake_camera_plugin_live_handles(void) {
  return live_handles;
}

static hl_camera_handle* fake_open(const hl_camera_settings* settings, hl_camera_stream* stream,
                                   char* error, size_t error_capacity) {
  if (settings->width_px <= 0 || settings->height_px <= 0) {
    snprintf(error, error_capacity, "fake camera: no camera of %dx%d", (int)settings->width_px,
             (int)settings->height_px);
    return NULL;
  }
  hl_camera_handle* handle = calloc(1, sizeof *handle);
  if (handle == NULL) return NULL;
  handle->wake_fd = eventfd(1, EFD_NONBLOCK | EFD_CLOEXEC); /* readable from the start */
  handle->width_px = settings->width_px;
  handle->height_px = settings->height_px;
  stream->width_px = handle->width_px;
  stream->height_px = handle->height_px;
  stream->wake_fd = handle->wake_fd;
  stream->description = "fake camera";
  ++live_handles;
  return handle;
}

/* Frame n: B = (x + n) mod 256, G = y mod 256, R = n mod 256; exposed at 1 ms + n ms. */
static hl_camera_read_status fake_read(hl_camera_handle* handle, hl_camera_frame* frame,
                                       char* error, size_t error_capacity) {
  const size_t row_bytes = (size_t)handle->width_px * 3;
  if (frame->stride_bytes < row_bytes ||
      frame->capacity_bytes < frame->stride_bytes * (size_t)(handle->height_px - 1) + row_bytes) {
    snprintf(error, error_capacity, "fake camera: buffer too small");
    return HL_CAMERA_FAILED;
  }
  const int64_t n = handle->frames++;
  for (int32_t y = 0; y < handle->height_px; ++y) {
    uint8_t* row = frame->bgr + (size_t)y * frame->stride_bytes;
    for (int32_t x = 0; x < handle->width_px; ++x) {
      row[3 * x + 0] = (uint8_t)((x + n) % 256);
      row[3 * x + 1] = (uint8_t)(y % 256);
      row[3 * x + 2] = (uint8_t)(n % 256);
    }
  }
  frame->t_ns = 1000000 + n * 1000000;
  return HL_CAMERA_FRAME;
}

static void fake_close(hl_camera_handle* handle) {
  close(handle->wake_fd);
  free(handle);
  --live_handles;
}

/* A table as the first version-1 plugins were built (it ended at close, before open_file). */
#ifndef FAKE_STRUCT_SIZE
#define FAKE_STRUCT_SIZE sizeof(hl_camera_plugin)
#endif

/* Without the entry: the same table under a name the loader does not look for. */
#ifdef FAKE_NO_ENTRY
#define FAKE_ENTRY some_other_camera_plugin
#else
#define FAKE_ENTRY hatchlight_camera_plugin
#endif
__attribute__((visibility("default"))) const hl_camera_plugin* FAKE_ENTRY(void) {
  static const hl_camera_plugin plugin = {
      .abi_version = FAKE_ABI_VERSION,
      .struct_size = FAKE_STRUCT_SIZE,
      .name = "fake camera plugin",
      .open = fake_open,
      .read = fake_read,
      .close = fake_close,
  };
  return &plugin;
}
