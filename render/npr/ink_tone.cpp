#include "npr/ink_tone.h"

#include "image/colour_space.h"
#include "npr/style.h"

namespace hatchlight::npr {
namespace {

float luminance(const glm::vec3& linear) {
  return image::rec709_luminance(linear.r, linear.g, linear.b);
}

}  // namespace

std::vector<float> tone_of_rgba(std::span<const std::uint8_t> rgba, const glm::vec3& ink_srgb,
                                const glm::vec3& paper_srgb) {
  const float ink = luminance(srgb_to_linear(ink_srgb));
  const float paper = luminance(srgb_to_linear(paper_srgb));
  std::vector<float> tone(rgba.size() / 4);
  for (std::size_t i = 0; i < tone.size(); ++i) {
    glm::vec3 encoded(rgba[i * 4], rgba[i * 4 + 1], rgba[i * 4 + 2]);
    tone[i] = (luminance(srgb_to_linear(encoded / 255.0f)) - ink) / (paper - ink);
  }
  return tone;
}

}  // namespace hatchlight::npr
