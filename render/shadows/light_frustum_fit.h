#pragma once
// Fits the light's frustum each frame to what can cast a visible shadow. Only casters
// need to be inside the map: a receiver point outside the casters' cone from the light
// is lit whatever it is, so the shader treats "outside" as lit; depth spans the casters'
// near side to the farthest receiver.
#include <glm/glm.hpp>

#include "scene/mesh.h"
#include "scene/scene.h"

namespace hatchlight::shadows {

struct LightFrustum {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::mat4 view_projection{1.0f};
  float near_m = 0.1f;
  float far_m = 100.0f;
  bool perspective = true;
  // The world size of one texel: at 1 m from the light (perspective) or everywhere (ortho).
  float texel_m_at_unit_distance = 0.0f;
};

// Point lights get a perspective frustum around the casters' bounding sphere (a light
// inside that sphere gets the widest cone a single map allows, 120°); directional lights an
// orthographic box. `map_size_texels` sets the texel size.
LightFrustum fit_light_frustum(const scene::LightPose& light, const scene::Aabb& casters,
                               const scene::Aabb& receivers, int map_size_texels);

}  // namespace hatchlight::shadows
