/* The camera plugin's ABI: what a frame source built as a separate shared module (the libcamera
 * one, hatchlight-camera-libcamera.so; the recorded one, hatchlight-camera-file.so) exports, and
 * what the programs that dlopen it call. Plain
 * C, so the module and the programs may be built by different compilers against different
 * libraries: a plugin rebuilt on Raspberry Pi OS against its own libcamera loads into packages
 * built on Debian. No C++ type, exception or allocation crosses it: strings are the caller's
 * buffers or the plugin's (valid while the handle lives), pixels go into the caller's buffer.
 *
 * A module exports one symbol, HL_CAMERA_PLUGIN_ENTRY, returning its table. The loader refuses a
 * table whose abi_version is not its own (a plugin built for another release: rebuild it with
 * deploy/build-camera-plugin.sh). Change the version for any change below other than a new
 * function appended at the end (the loader checks struct_size for those).
 */
#ifndef HATCHLIGHT_CAMERA_PLUGIN_ABI_H
#define HATCHLIGHT_CAMERA_PLUGIN_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HL_CAMERA_PLUGIN_ABI_VERSION 1u
#define HL_CAMERA_PLUGIN_ENTRY "hatchlight_camera_plugin"

/* What the caller asks for; the plugin may deliver another size (the camera's nearest). */
typedef struct hl_camera_settings {
  const char* camera_id; /* "" or NULL: the first camera */
  int32_t width_px;
  int32_t height_px;
} hl_camera_settings;

/* What open_file() is asked for: a recording played like a live camera. */
typedef struct hl_camera_file_settings {
  const char* path;    /* a video file, or an image sequence such as "shots/frame-%04d.png" */
  double frames_per_s; /* 0: the file's own rate (30 where it has none) */
  int32_t loop;        /* non-zero: start again at the end; else the source ends there */
} hl_camera_file_settings;

/* What open() or open_file() delivers: frames are width_px × height_px, 8-bit B, G, R. */
typedef struct hl_camera_stream {
  int32_t width_px;
  int32_t height_px;
  /* Readable (POLLIN) when read() has something: one fd for the caller's poll() loop. */
  int wake_fd;
  /* "libcamera /base/soc/i2c0mux/i2c@1/imx219@10 640x480", for logs; valid until close(). */
  const char* description;
} hl_camera_stream;

/* The caller's buffer for one frame: height_px rows of width_px × 3 bytes, stride_bytes apart. */
typedef struct hl_camera_frame {
  uint8_t* bgr;
  size_t stride_bytes;
  size_t capacity_bytes;
  int64_t t_ns; /* written by read(): CLOCK_MONOTONIC time of exposure */
} hl_camera_frame;

typedef enum hl_camera_read_status {
  HL_CAMERA_FRAME = 0,     /* the buffer holds a new frame */
  HL_CAMERA_NOT_READY = 1, /* nothing waiting */
  HL_CAMERA_FAILED = 2,    /* `error` says why; the source may deliver again later */
  HL_CAMERA_ENDED = 3,     /* the source will deliver nothing more */
} hl_camera_read_status;

typedef struct hl_camera_handle hl_camera_handle;

/* abi_version and struct_size stay the first two fields in every version of the ABI, so a
 * loader can read them from a module of any version. */
typedef struct hl_camera_plugin {
  uint32_t abi_version; /* HL_CAMERA_PLUGIN_ABI_VERSION the module was built with */
  uint32_t struct_size; /* sizeof(hl_camera_plugin) the module was built with */
  /* "libcamera 0.0.3 (built against 0.0.3)": what the module is, for logs and status. */
  const char* name;
  /* NULL on failure, with the reason in `error` (NUL-terminated, at most error_capacity). */
  hl_camera_handle* (*open)(const hl_camera_settings* settings, hl_camera_stream* stream,
                            char* error, size_t error_capacity);
  /* Never blocks. Call after wake_fd polled readable. */
  hl_camera_read_status (*read)(hl_camera_handle* handle, hl_camera_frame* frame, char* error,
                                size_t error_capacity);
  /* Stops the source and frees everything its opener made, wake_fd included. */
  void (*close)(hl_camera_handle* handle);
  /* Appended (a table whose struct_size ends before it has none): a recording instead of a
   * camera, read and closed like one. A plugin leaves NULL the opener it does not have: the
   * libcamera one has no open_file, the file one no open. */
  hl_camera_handle* (*open_file)(const hl_camera_file_settings* settings, hl_camera_stream* stream,
                                 char* error, size_t error_capacity);
} hl_camera_plugin;

/* The first version-1 table ended at close: every table is at least this long. */
#define HL_CAMERA_PLUGIN_MIN_STRUCT_SIZE \
  (offsetof(hl_camera_plugin, close) + sizeof(void (*)(hl_camera_handle*)))

typedef const hl_camera_plugin* (*hl_camera_plugin_entry)(void);

#ifdef __cplusplus
}
#endif

#endif /* HATCHLIGHT_CAMERA_PLUGIN_ABI_H */
