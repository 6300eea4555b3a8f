/* The image codecs module's ABI: hatchlight-image-codecs.so reads image files of any format
 * OpenCV's imgcodecs reads (Radiance .hdr environment probes; `hatchlight mr-detect`'s photos)
 * and encodes PNG. It is a module of its own because imgcodecs maps GDAL, poppler, OpenEXR and
 * more at program start, tens of MB resident that a kiosk showing PNG probes never needs: the
 * renderer dlopens it on first use. Plain C, like the camera plugin's ABI (camera_plugin_abi.h):
 * no C++ type or exception crosses it; pixels and bytes stay the module's until release().
 *
 * The module exports one symbol, HL_IMAGE_CODECS_ENTRY, returning its table; the loader refuses
 * a table of another abi_version. Change the version for any change below other than a new
 * function appended at the end (the loader checks struct_size for those).
 */
#ifndef HATCHLIGHT_IMAGE_CODECS_ABI_H
#define HATCHLIGHT_IMAGE_CODECS_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HL_IMAGE_CODECS_ABI_VERSION 1u
#define HL_IMAGE_CODECS_ENTRY "hatchlight_image_codecs"

typedef enum hl_image_read_mode {
  HL_IMAGE_READ_BGR8 = 0,      /* 8-bit B, G, R (imgcodecs' IMREAD_COLOR) */
  HL_IMAGE_READ_GREY8 = 1,     /* 8-bit grey (IMREAD_GRAYSCALE) */
  HL_IMAGE_READ_BGR_DEPTH = 2, /* B, G, R at the file's own depth: float32 for .hdr */
} hl_image_read_mode;

/* Pixels: height_px rows of width_px × channels × bytes_per_channel bytes, stride_bytes apart. */
typedef struct hl_image_pixels {
  int32_t width_px;
  int32_t height_px;
  int32_t channels;          /* 1 (grey) or 3 (B, G, R) */
  int32_t bytes_per_channel; /* 1 (uint8), 2 (uint16) or 4 (float32) */
  size_t stride_bytes;
  const uint8_t* data;
} hl_image_pixels;

/* What a call made (decoded pixels); valid until release(). */
typedef struct hl_image_buffer hl_image_buffer;

/* abi_version and struct_size stay the first two fields in every version of the ABI. */
typedef struct hl_image_codecs {
  uint32_t abi_version; /* HL_IMAGE_CODECS_ABI_VERSION the module was built with */
  uint32_t struct_size; /* sizeof(hl_image_codecs) the module was built with */
  const char* name;     /* "OpenCV 4.6.0 imgcodecs", for logs */
  /* The file at `path` into `pixels`. NULL on failure, with the reason in `error`
   * (NUL-terminated, at most error_capacity; it does not repeat the path). */
  hl_image_buffer* (*read_file)(const char* path, hl_image_read_mode mode, hl_image_pixels* pixels,
                                char* error, size_t error_capacity);
  void (*release)(hl_image_buffer* buffer);
} hl_image_codecs;

typedef const hl_image_codecs* (*hl_image_codecs_entry)(void);

#ifdef __cplusplus
}
#endif

#endif /* HATCHLIGHT_IMAGE_CODECS_ABI_H */
