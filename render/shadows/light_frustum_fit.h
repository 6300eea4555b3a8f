#pragma once
// Fits the light's frustum each frame to what can cast a visible shadow. Only casters
// need to be inside the map: a receiver point outside the casters' cone from the light
// is lit whatever it is, so the shader treats "outside" as lit; depth spans the casters'
// near side to the farthest receiver.
#include <array>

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

// Point lights get a perspective frustum: the narrowest of the cone round the casters'
// bounding sphere (a light inside it gets the widest cone a single map allows, 120°: see
// needs_cube_map), the cone round the receivers in view (a close-up of a large floor: only
// what the camera sees needs shadows, and every caster of those lies inside their cone) and,
// for a spot, its own cone. Directional lights get an orthographic box round the casters'
// sphere, or round the receivers in view where those are smaller.
// `receivers` should be receivers_in_view(); `map_size_texels` sets the texel size.
LightFrustum fit_light_frustum(const scene::LightPose& light, const scene::Aabb& casters,
                               const scene::Aabb& receivers, int map_size_texels);

// The part of `receivers` the camera can see: their box clipped to the box of the camera's
// frustum (`view_projection`'s NDC cube). All of `receivers` when nothing of them is in view.
scene::Aabb receivers_in_view(const scene::Aabb& receivers, const glm::mat4& view_projection);

// The widest cone one perspective map covers well, as a half angle: wider, texels stretch
// at the edges faster than the bias can follow.
inline constexpr float kWidestSingleMapHalfAngleDeg = 60.0f;

// A point light that sees its casters over more than kWidestSingleMapHalfAngleDeg (it is
// among or very near them) needs a cube map: one map would leave casters outside it unlit.
bool needs_cube_map(const scene::LightPose& light, const scene::Aabb& casters);

// Six 90° faces round a point light, in the order of GL_TEXTURE_CUBE_MAP_POSITIVE_X + i,
// depth from near_m (short of the nearest caster) to far_m (the farthest receiver).
struct CubeFrustum {
  std::array<glm::mat4, 6> face_view_projection{};
  float near_m = 0.01f;
  float far_m = 100.0f;
  float texel_m_at_unit_distance = 0.0f;  // a face is 2 m wide at 1 m
};

CubeFrustum fit_cube_frustum(const scene::LightPose& light, const scene::Aabb& casters,
                             const scene::Aabb& receivers, int map_size_texels);

}  // namespace hatchlight::shadows
