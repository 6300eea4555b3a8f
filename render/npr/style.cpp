#include "npr/style.h"

#include <cmath>

namespace hatchlight::npr {

TonalArtMapParams tonal_art_map_params(const Style& style) {
  TonalArtMapParams params;
  params.stroke.width_texels = style.stroke_width_texels;
  return params;
}

glm::vec3 srgb_to_linear(const glm::vec3& srgb) {
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    float c = srgb[i];
    out[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  }
  return out;
}

glm::vec3 linear_to_srgb(const glm::vec3& linear) {
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    float c = glm::clamp(linear[i], 0.0f, 1.0f);
    out[i] = c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  }
  return out;
}

}  // namespace hatchlight::npr
