#pragma once
// Slides for the projector (projector.h), drawn on the CPU: R8, 255 = clear glass.
// "window": four panes in a frame (a sunlit window); "stripes": vertical bars. Pure CPU.
#include <cstdint>
#include <string_view>
#include <vector>

namespace hatchlight::scene {

inline constexpr int kGoboSizeTexels = 128;

bool is_gobo_name(std::string_view name);
// Rows bottom to top (v up), kGoboSizeTexels square; throws std::invalid_argument for an
// unknown name.
std::vector<std::uint8_t> gobo_image(std::string_view name);

}  // namespace hatchlight::scene
