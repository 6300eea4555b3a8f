#pragma once
// How the ink looks: stroke angles, density and width, tone curve, shadow hatch density,
// colours, outline weight. Styles are data (config/styles.toml, npr/style_file.h); the
// `style` control picks one by name.
#include <string>

#include <glm/glm.hpp>

#include "npr/tonal_art_map.h"

namespace hatchlight::npr {

struct Style {
  std::string name = "ink";
  float light_hatch_angle_deg = 0.0f;    // base hatch, relative to the surface's hatch axis
  float shadow_hatch_angle_deg = 70.0f;  // the crossing hatch in cast shadow
  float hatch_density = 1.0f;            // strokes per unit of the meshes' hatch coordinates
  float stroke_width_texels = 2.0f;      // in the tonal art map, the same at every mip level
  float ambient_tone = 0.12f;            // tone where N·L = 0 (0 black ... 1 paper)
  float shadow_ink_near = 0.85f;         // ink coverage of a shadow at its occluder
  float shadow_ink_far = 0.5f;           // ... and at occluder_falloff_m from it
  float occluder_falloff_m = 2.5f;
  glm::vec3 ink_srgb{0.08f, 0.07f, 0.09f};
  glm::vec3 paper_srgb{0.97f, 0.95f, 0.90f};
  float outline_width_scale = 1.0f;         // outline width = outline.width_px control x this
  glm::vec3 glow_srgb{1.0f, 0.78f, 0.25f};  // the tint round glowing objects (glow.enabled)
};

// The tonal art map a style draws with: the default map with the style's stroke width.
TonalArtMapParams tonal_art_map_params(const Style& style);

glm::vec3 srgb_to_linear(const glm::vec3& srgb);
glm::vec3 linear_to_srgb(const glm::vec3& linear);

}  // namespace hatchlight::npr
