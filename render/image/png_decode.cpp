#include "image/png_decode.h"

#include "image/colour_space.h"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstring>
#include <string>
#include <vector>

namespace hatchlight::image {
namespace {

struct MemoryReader {
  std::span<const uint8_t> bytes;
  size_t at = 0;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (length > reader->bytes.size() - reader->at) png_error(png, "read beyond end of data");
  std::memcpy(out, reader->bytes.data() + reader->at, length);
  reader->at += length;
}

// What read_rows gives: the rows as 8- or 16-bit RGB, or where it failed.
struct PngRows {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  bool sixteen = false;
  bool linear = false;  // the file says gAMA 1.0
  bool header_read = false;
  std::vector<uint8_t> bytes;
  std::vector<png_bytep> pointers;
  std::string error;       // libpng's message
  std::string warning;     // its last warning (a user limit's reason comes as one)
  std::string over_limit;  // set when the size is refused
};

// libpng's error and warnings: kept for the exception thrown after longjmp.
void keep_error(png_structp png, png_const_charp message) {
  static_cast<PngRows*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

void keep_warning(png_structp png, png_const_charp message) {
  static_cast<PngRows*>(png_get_error_ptr(png))->warning = message;
}

// png_struct and png_info, freed on every path out.
struct PngReadStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReadStructs() { png_destroy_read_struct(&png, &info, nullptr); }
};

// The size IHDR states (bytes 16 to 23 of every PNG, big-endian), for the error of a file
// libpng's user limits refused.
std::string stated_size(std::span<const uint8_t> bytes) {
  if (bytes.size() < 24) return {};
  const auto big_endian = [&](size_t at) {
    return (uint32_t(bytes[at]) << 24) | (uint32_t(bytes[at + 1]) << 16) |
           (uint32_t(bytes[at + 2]) << 8) | uint32_t(bytes[at + 3]);
  };
  return std::to_string(big_endian(16)) + " x " + std::to_string(big_endian(20)) + " px";
}

std::string limits_text(int max_side_px, long long max_texels) {
  return "at most " + std::to_string(max_side_px) + " px a side and " + std::to_string(max_texels) +
         " texels";
}

// Every libpng call under one setjmp, with all state in `rows` (nothing here to clobber).
// False when libpng failed (rows.error) or the size was refused (rows.over_limit).
// keep_alpha: RGBA (opaque where the file has no alpha), else RGB.
bool read_rows(PngReadStructs& structs, int max_side_px, long long max_texels, bool keep_alpha,
               PngRows& rows) {
  if (setjmp(png_jmpbuf(structs.png)) != 0) return false;
  // libpng refuses a larger header itself, before allocating rows.
  png_set_user_limits(structs.png, png_uint_32(max_side_px), png_uint_32(max_side_px));
  png_read_info(structs.png, structs.info);
  rows.width = png_get_image_width(structs.png, structs.info);
  rows.height = png_get_image_height(structs.png, structs.info);
  rows.header_read = true;
  if ((long long)rows.width * (long long)rows.height > max_texels) {
    rows.over_limit = std::to_string(rows.width) + " x " + std::to_string(rows.height) + " px; " +
                      limits_text(max_side_px, max_texels);
    return false;
  }
  // A file that says it is linear (gAMA 1.0) is taken as such; every other is sRGB-encoded.
  double file_gamma = 0.0;
  rows.linear = png_get_gAMA(structs.png, structs.info, &file_gamma) != 0 &&
                std::abs(file_gamma - 1.0) < 0.01;
  png_set_expand(structs.png);  // palette, grey under 8 bits, tRNS: to 8-bit (or 16) channels
  png_set_gray_to_rgb(structs.png);
  if (keep_alpha) {
    png_set_add_alpha(structs.png, 0xffff, PNG_FILLER_AFTER);  // no-op where there is one
  } else {
    png_set_strip_alpha(structs.png);
  }
  png_set_swap(structs.png);  // 16-bit samples in this machine's (little-endian) order
  png_read_update_info(structs.png, structs.info);
  rows.sixteen = png_get_bit_depth(structs.png, structs.info) == 16;
  const size_t row_bytes = png_get_rowbytes(structs.png, structs.info);
  rows.bytes.resize(row_bytes * rows.height);
  rows.pointers.resize(rows.height);
  for (png_uint_32 y = 0; y < rows.height; ++y) rows.pointers[y] = &rows.bytes[row_bytes * y];
  png_read_image(structs.png, rows.pointers.data());
  png_read_end(structs.png, nullptr);
  return true;
}

// The rows, or ImageDecodeError naming what is wrong.
PngRows decode_rows(std::span<const uint8_t> bytes, int max_side_px, long long max_texels,
                    bool keep_alpha) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) {
    throw ImageDecodeError("not a PNG file (no PNG signature)");
  }
  PngRows rows;
  PngReadStructs structs;
  structs.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &rows, keep_error, keep_warning);
  if (structs.png == nullptr) throw ImageDecodeError("libpng could not start");
  structs.info = png_create_info_struct(structs.png);
  MemoryReader reader{bytes};
  png_set_read_fn(structs.png, &reader, read_from_memory);
  if (!read_rows(structs, max_side_px, max_texels, keep_alpha, rows)) {
    if (!rows.over_limit.empty()) throw ImageDecodeError(rows.over_limit);
    if (rows.warning.find("exceeds user limit") != std::string::npos) {
      throw ImageDecodeError(stated_size(bytes) + "; " + limits_text(max_side_px, max_texels));
    }
    throw ImageDecodeError(rows.header_read ? "corrupt or truncated PNG data (" + rows.error + ")"
                                            : "not a readable PNG file (" + rows.error + ")");
  }
  return rows;
}

}  // namespace

AlphaImage decode_png_alpha(std::span<const uint8_t> bytes, int max_side_px, long long max_texels) {
  const PngRows rows = decode_rows(bytes, max_side_px, max_texels, true);
  AlphaImage out{int(rows.width), int(rows.height),
                 std::vector<uint8_t>(size_t(rows.width) * rows.height)};
  const size_t sample_bytes = rows.sixteen ? 2 : 1;
  for (size_t i = 0; i < out.alpha.size(); ++i) {
    // The most significant byte of a 16-bit sample: little-endian after png_set_swap.
    out.alpha[i] = rows.bytes[(i * 4 + 3) * sample_bytes + (sample_bytes - 1)];
  }
  return out;
}

LinearRgbImage decode_png_linear(std::span<const uint8_t> bytes, int max_side_px,
                                 long long max_texels) {
  const PngRows rows = decode_rows(bytes, max_side_px, max_texels, false);
  LinearRgbImage out{int(rows.width), int(rows.height),
                     std::vector<float>(size_t(rows.width) * rows.height * 3)};
  // One table per possible sample value: 256 or 65536 entries, cheaper than pow per texel.
  std::vector<float> decode(rows.sixteen ? 65536 : 256);
  for (size_t v = 0; v < decode.size(); ++v) {
    const float encoded = float(v) / float(decode.size() - 1);
    decode[v] = rows.linear ? encoded : srgb_to_linear(encoded);
  }
  for (size_t i = 0; i < out.rgb.size(); ++i) {
    uint16_t sample = rows.bytes[i];
    if (rows.sixteen) std::memcpy(&sample, &rows.bytes[i * 2], 2);
    out.rgb[i] = decode[sample];
  }
  return out;
}

}  // namespace hatchlight::image
