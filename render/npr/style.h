#pragma once
// How the ink looks: stroke angles, tone curve, shadow hatch density, colours.
#include <glm/glm.hpp>

namespace hatchlight::npr {

struct Style {
  float light_hatch_angle_deg = 0.0f;    // base hatch, relative to the surface's hatch axis
  float shadow_hatch_angle_deg = 70.0f;  // the crossing hatch in cast shadow
  float ambient_tone = 0.12f;            // tone where N·L = 0 (0 black ... 1 paper)
  float shadow_ink_near = 0.85f;         // ink coverage of a shadow at its occluder
  float shadow_ink_far = 0.5f;           // ... and at occluder_falloff_m from it
  float occluder_falloff_m = 2.5f;
  glm::vec3 ink_srgb{0.08f, 0.07f, 0.09f};
  glm::vec3 paper_srgb{0.97f, 0.95f, 0.90f};
};

glm::vec3 srgb_to_linear(const glm::vec3& srgb);
glm::vec3 linear_to_srgb(const glm::vec3& linear);

}  // namespace hatchlight::npr
