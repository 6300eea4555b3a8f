#include <algorithm>
#include <charconv>
#include <string>
#include <string_view>

#include "image/radiance_hdr.h"

namespace hatchlight::image {
namespace {

// Header lines are short; a header longer than this is no Radiance file.
constexpr size_t kMaxRadianceHeaderBytes = 64 * 1024;

bool parse_int(std::string_view text, int& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc{} && end == text.data() + text.size();
}

}  // namespace

RadianceSize read_radiance_size(std::span<const uint8_t> bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()),
                              std::min(bytes.size(), kMaxRadianceHeaderBytes));
  if (!text.starts_with("#?")) {
    throw ImageDecodeError("not a Radiance .hdr file (no \"#?RADIANCE\" first line)");
  }
  size_t at = 0;
  bool blank_seen = false;
  while (true) {
    const size_t end = text.find('\n', at);
    if (end == std::string_view::npos) {
      throw ImageDecodeError("truncated Radiance header (no resolution line)");
    }
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    if (!blank_seen) {
      if (line.starts_with("FORMAT=") && line != "FORMAT=32-bit_rle_rgbe") {
        throw ImageDecodeError("Radiance " + std::string(line) + " is not read (only RGBE)");
      }
      blank_seen = line.empty();
      continue;
    }
    // "-Y HEIGHT +X WIDTH": rows top to bottom, each left to right.
    const size_t x_at = line.find(" +X ");
    RadianceSize size;
    if (!line.starts_with("-Y ") || x_at == std::string_view::npos ||
        !parse_int(line.substr(3, x_at - 3), size.height) ||
        !parse_int(line.substr(x_at + 4), size.width)) {
      throw ImageDecodeError("Radiance resolution line \"" + std::string(line.substr(0, 40)) +
                             "\" is not \"-Y HEIGHT +X WIDTH\"");
    }
    if (size.width <= 0 || size.height <= 0) {
      throw ImageDecodeError("Radiance image of " + std::to_string(size.width) + " x " +
                             std::to_string(size.height) + " px");
    }
    return size;
  }
}

RadianceSize checked_radiance_size(std::span<const uint8_t> bytes, int max_side_px,
                                   long long max_texels) {
  const RadianceSize size = read_radiance_size(bytes);
  if (size.width > max_side_px || size.height > max_side_px ||
      (long long)size.width * size.height > max_texels) {
    throw ImageDecodeError(std::to_string(size.width) + " x " + std::to_string(size.height) +
                           " px; at most " + std::to_string(max_side_px) + " px a side and " +
                           std::to_string(max_texels) + " texels");
  }
  return size;
}

}  // namespace hatchlight::image
