#include "npr/style.h"

#include "image/colour_space.h"

namespace hatchlight::npr {

TonalArtMapParams tonal_art_map_params(const Style& style) {
  TonalArtMapParams params;
  params.stroke.width_texels = style.stroke_width_texels;
  return params;
}

glm::vec3 srgb_to_linear(const glm::vec3& srgb) {
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = image::srgb_to_linear(srgb[i]);
  return out;
}

glm::vec3 linear_to_srgb(const glm::vec3& linear) {
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = image::linear_to_srgb(linear[i]);
  return out;
}

}  // namespace hatchlight::npr
