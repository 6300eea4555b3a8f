#pragma once
// PNG and PFM encoding, and writing files so a reader never sees half of one.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hatchlight::image {

// RGBA8 pixels with rows bottom to top (as glReadPixels gives them) → PNG bytes (RGB,
// rows top to bottom). Fast compression: frames are written every frame.
std::vector<uint8_t> encode_png_rgb(std::span<const uint8_t> rgba_bottom_up, int width, int height);
// The same with its alpha kept (RGBA PNG): sprites' cut-outs.
std::vector<uint8_t> encode_png_rgba(std::span<const uint8_t> rgba_bottom_up, int width,
                                     int height);
// 8-bit grey pixels, rows top to bottom `stride_bytes` apart → a grey PNG: mr-detect's mask.
std::vector<uint8_t> encode_png_grey(const uint8_t* grey_top_down, std::size_t stride_bytes,
                                     int width, int height);

// Greyscale PFM ("Pf"), little-endian, scale -1.0, rows bottom to top (docs/architecture.md,
// "Formats").
std::vector<uint8_t> encode_pfm(std::span<const float> values_bottom_up, int width, int height);

struct PfmImage {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // rows bottom to top
};
// Throws std::runtime_error naming the file and what is wrong.
PfmImage read_pfm(const std::string& path);

// The whole file, or nullopt when it cannot be opened.
std::optional<std::string> read_whole_file(const std::string& path);

// Writes to PATH.tmp-PID in the same folder, then renames over PATH. Throws on failure. The
// temporary file is removed if SIGINT or SIGTERM ends the program meanwhile, once main() has
// called remove_temporary_files_on_signal() (temporary_files.h).
void write_file_atomically(const std::string& path, std::span<const uint8_t> bytes);
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace hatchlight::image
