#include "scene/billboard.h"

#include <cmath>

#include "scene/scene.h"

namespace hatchlight::scene {
namespace {

// Below this fraction of the eye's distance the eye is taken to be on the axis.
constexpr float kOnAxisFraction = 1e-4f;

glm::vec3 camera_forward(const Camera& camera) {
  return glm::normalize(camera.target_m - camera.eye_m);
}

// The camera's screen up: camera.up made perpendicular to where it looks.
glm::vec3 screen_up(const Camera& camera) {
  const glm::vec3 forward = camera_forward(camera);
  return glm::normalize(camera.up - forward * glm::dot(camera.up, forward));
}

}  // namespace

BillboardBasis billboard_basis(const BillboardParams& params, const Camera& camera,
                               const glm::vec3& foot_m) {
  BillboardBasis basis;
  if (params.facing == BillboardFacing::Screen) {
    basis.normal = -camera_forward(camera);
    basis.up = screen_up(camera);
  } else {
    basis.up = glm::normalize(params.axis);
    const glm::vec3 to_eye = camera.eye_m - foot_m;
    glm::vec3 across = to_eye - basis.up * glm::dot(to_eye, basis.up);
    if (glm::length(across) <= kOnAxisFraction * glm::length(to_eye)) {
      // Looking along the axis: the camera's screen up is perpendicular to it.
      const glm::vec3 up = screen_up(camera);
      across = up - basis.up * glm::dot(up, basis.up);
      // The eye on the foot itself with the axis along the screen up: face the camera.
      if (glm::length(across) < 1e-4f) across = -camera_forward(camera);
    }
    basis.normal = glm::normalize(across);
  }
  basis.right = glm::cross(basis.up, basis.normal);
  return basis;
}

glm::vec2 sprite_hatch_per_uv(const BillboardParams& params) {
  return glm::vec2(params.width_m, params.height_m) * params.strokes_per_m;
}

Mesh make_billboard(const BillboardParams& params, const BillboardBasis& basis) {
  Mesh mesh;
  const glm::vec2 hatch = sprite_hatch_per_uv(params);
  for (int corner = 0; corner < 4; ++corner) {
    const glm::vec2 uv(float(corner & 1), float(corner >> 1));
    const glm::vec3 p =
        basis.right * ((uv.x - 0.5f) * params.width_m) + basis.up * (uv.y * params.height_m);
    mesh.vertices.push_back({p, basis.normal, uv * hatch});
  }
  mesh.indices = {0, 1, 2, 1, 3, 2};
  return mesh;
}

bool parse_sprite(std::string_view name, Sprite& sprite) {
  if (name == "tree")
    sprite = Sprite::Tree;
  else if (name == "figure")
    sprite = Sprite::Figure;
  else if (name == "card")
    sprite = Sprite::Card;
  else
    return false;
  return true;
}

}  // namespace hatchlight::scene
