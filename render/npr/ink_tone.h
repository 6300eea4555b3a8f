#pragma once
// Reading tone back from a picture: where each pixel's luminance lies between the ink and
// the paper, mixed in linear light as the ink ramp mixes them. Pure CPU.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace hatchlight::npr {

// Tone per pixel (0 = ink ... 1 = paper, unclamped) of an sRGB-encoded RGBA8 image.
std::vector<float> tone_of_rgba(std::span<const std::uint8_t> rgba, const glm::vec3& ink_srgb,
                                const glm::vec3& paper_srgb);

}  // namespace hatchlight::npr
