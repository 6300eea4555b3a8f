#pragma once
// The near-plane clip volume (Everitt & Kilgard 2002): the convex hull of the camera's
// near-plane rectangle and the light (for a directional light, the rectangle swept towards
// it). A shadow volume that reaches into it can be cut open by the near plane, so z-pass
// counting is only safe for casters wholly outside it. Pure CPU (glm only).
#include <array>
#include <vector>

#include <glm/glm.hpp>

namespace hatchlight::shadows {

class NearClipVolume {
 public:
  // `inverse_view_projection`: the camera's; `light`: (position, 1) or (direction towards
  // the light, 0), world space.
  NearClipVolume(const glm::mat4& inverse_view_projection, const glm::vec4& light);
  // Conservative: false only when the sphere is certainly outside (then z-pass is exact).
  bool may_intersect(const glm::vec3& centre_m, float radius_m) const;

 private:
  std::vector<glm::vec4> planes_;  // inside: dot(plane.xyz, p) + plane.w >= 0
};

}  // namespace hatchlight::shadows
