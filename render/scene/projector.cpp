#include "scene/projector.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace hatchlight::scene {

// Near and far only bound the depth the projection never uses; what it lights is clipped by
// w > 0 and the side planes.
constexpr float kProjectorNearM = 0.05f;
constexpr float kProjectorFarM = 1000.0f;

glm::mat4 Projector::view_projection() const {
  return glm::perspective(glm::radians(fov_y_deg), aspect, kProjectorNearM, kProjectorFarM) *
         glm::lookAt(position_m, target_m, up);
}

std::optional<glm::vec2> projector_uv(const Projector& projector, const glm::vec3& point_m) {
  const glm::vec4 clip = projector.view_projection() * glm::vec4(point_m, 1.0f);
  if (!(clip.w > 1e-6f)) return std::nullopt;
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  if (std::abs(ndc.x) > 1.0f || std::abs(ndc.y) > 1.0f) return std::nullopt;
  return ndc * 0.5f + 0.5f;
}

}  // namespace hatchlight::scene
