#include "scene/gobo.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hatchlight::scene {
namespace {

constexpr int kFrameTexels = 12;  // the window's frame ...
constexpr int kBarTexels = 8;     // ... and the cross of bars between its panes
constexpr int kStripeTexels = 16;

bool window_glass(int x, int y) {
  const int n = kGoboSizeTexels;
  const bool frame =
      x < kFrameTexels || y < kFrameTexels || x >= n - kFrameTexels || y >= n - kFrameTexels;
  const bool bars = std::abs(2 * x + 1 - n) < kBarTexels || std::abs(2 * y + 1 - n) < kBarTexels;
  return !frame && !bars;
}

}  // namespace

bool is_gobo_name(std::string_view name) { return name == "window" || name == "stripes"; }

std::vector<std::uint8_t> gobo_image(std::string_view name) {
  if (!is_gobo_name(name)) throw std::invalid_argument("no gobo '" + std::string(name) + "'");
  std::vector<std::uint8_t> texels(std::size_t(kGoboSizeTexels) * kGoboSizeTexels);
  for (int y = 0; y < kGoboSizeTexels; ++y) {
    for (int x = 0; x < kGoboSizeTexels; ++x) {
      const bool glass = name == "window" ? window_glass(x, y) : (x / kStripeTexels) % 2 == 0;
      texels[std::size_t(y) * kGoboSizeTexels + std::size_t(x)] = glass ? 255 : 0;
    }
  }
  return texels;
}

}  // namespace hatchlight::scene
