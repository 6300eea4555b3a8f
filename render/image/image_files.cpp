#include "image/image_files.h"

#include <png.h>
#include <unistd.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include "image/temporary_files.h"

namespace hatchlight::image {

namespace {

// channels: 1 (grey), 3 (RGB) or 4 (RGBA); fill_row(y, row) writes output row y (top to
// bottom) of width x channels bytes.
template <typename FillRow>
std::vector<uint8_t> encode_png(int width, int height, int channels, FillRow fill_row) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<uint8_t> out;
  std::vector<uint8_t> row(size_t(width) * size_t(channels));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("PNG encoding failed");
  }
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t length) {
        auto* buffer = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(p));
        buffer->insert(buffer->end(), data, data + length);
      },
      nullptr);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8,
               channels == 4   ? PNG_COLOR_TYPE_RGB_ALPHA
               : channels == 3 ? PNG_COLOR_TYPE_RGB
                               : PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_SUB);
  // A grey image here is data (a mask), not a picture.
  if (channels != 1) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    fill_row(y, row.data());
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

// The first `channels` of each RGBA8 texel, rows turned top to bottom.
std::vector<uint8_t> encode_png_from_rgba(std::span<const uint8_t> rgba_bottom_up, int width,
                                          int height, int channels) {
  return encode_png(width, height, channels, [&](int y, uint8_t* row) {
    const uint8_t* source = rgba_bottom_up.data() + size_t(height - 1 - y) * size_t(width) * 4;
    for (int x = 0; x < width; ++x) {
      std::memcpy(&row[size_t(x) * size_t(channels)], source + size_t(x) * 4, size_t(channels));
    }
  });
}

}  // namespace

std::vector<uint8_t> encode_png_rgb(std::span<const uint8_t> rgba_bottom_up, int width,
                                    int height) {
  return encode_png_from_rgba(rgba_bottom_up, width, height, 3);
}

std::vector<uint8_t> encode_png_rgba(std::span<const uint8_t> rgba_bottom_up, int width,
                                     int height) {
  return encode_png_from_rgba(rgba_bottom_up, width, height, 4);
}

std::vector<uint8_t> encode_png_grey(const uint8_t* grey_top_down, std::size_t stride_bytes,
                                     int width, int height) {
  return encode_png(width, height, 1, [&](int y, uint8_t* row) {
    std::memcpy(row, grey_top_down + size_t(y) * stride_bytes, size_t(width));
  });
}

std::vector<uint8_t> encode_pfm(std::span<const float> values_bottom_up, int width, int height) {
  static_assert(std::endian::native == std::endian::little, "PFM here is little-endian");
  std::string header = "Pf\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n";
  std::vector<uint8_t> out(header.begin(), header.end());
  const auto* bytes = reinterpret_cast<const uint8_t*>(values_bottom_up.data());
  out.insert(out.end(), bytes, bytes + values_bottom_up.size_bytes());
  return out;
}

std::optional<std::string> read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

PfmImage read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string magic;
  PfmImage image;
  double scale = 0.0;
  in >> magic >> image.width >> image.height >> scale;
  if (!in || magic != "Pf") throw std::runtime_error(path + ": not a greyscale PFM (Pf) header");
  if (image.width <= 0 || image.height <= 0 || image.width > 65536 || image.height > 65536) {
    throw std::runtime_error(path + ": image size out of range");
  }
  if (scale >= 0.0) throw std::runtime_error(path + ": big-endian PFM is not supported");
  in.get();  // the single whitespace after the scale
  image.values.resize(size_t(image.width) * size_t(image.height));
  in.read(reinterpret_cast<char*>(image.values.data()),
          std::streamsize(image.values.size() * sizeof(float)));
  if (!in) throw std::runtime_error(path + ": truncated pixel data");
  return image;
}

void write_file_atomically(const std::string& path, std::span<const uint8_t> bytes) {
  std::string temporary = path + ".tmp-" + std::to_string(getpid());
  // Removed if SIGINT or SIGTERM ends the program before the rename (temporary_files.h).
  const PendingTemporaryFile pending(temporary);
  FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) throw std::system_error(errno, std::generic_category(), temporary);
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  ok = (std::fflush(file) == 0) && ok;
  ok = (std::fclose(file) == 0) && ok;
  if (!ok || std::rename(temporary.c_str(), path.c_str()) != 0) {
    int error = errno;
    std::remove(temporary.c_str());
    throw std::system_error(error, std::generic_category(), path);
  }
}

void write_file_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path,
                        std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace hatchlight::image
