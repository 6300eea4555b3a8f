#include "scene/mirror_planes.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>

namespace hatchlight::scene {
namespace {

// An eye closer to the plane than this fraction of its distance from the origin (at least
// 1e-6 m) counts as on it: such a mirror is seen edge-on and shows nothing.
constexpr float kEyeOnPlaneFraction = 1e-6f;

MirrorFace face(const glm::vec3& normal, const glm::vec3& centre, const glm::vec3& u,
                const glm::vec3& v) {
  return {normal, {centre - u - v, centre + u - v, centre + u + v, centre - u + v}};
}

}  // namespace

std::vector<MirrorFace> plane_mirror_faces(float size_x_m, float size_z_m) {
  return {face({0, 1, 0}, glm::vec3(0.0f), {0.5f * size_x_m, 0, 0}, {0, 0, 0.5f * size_z_m})};
}

std::vector<MirrorFace> disc_mirror_faces(float radius_m) {
  return {face({0, 1, 0}, glm::vec3(0.0f), {radius_m, 0, 0}, {0, 0, radius_m})};
}

std::vector<MirrorFace> box_mirror_faces(const glm::vec3& size_m) {
  const glm::vec3 half = 0.5f * size_m;
  std::vector<MirrorFace> faces;
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 u(0.0f), v(0.0f);
    u[(axis + 1) % 3] = half[(axis + 1) % 3];
    v[(axis + 2) % 3] = half[(axis + 2) % 3];
    for (float side : {1.0f, -1.0f}) {
      glm::vec3 normal(0.0f);
      normal[axis] = side;
      faces.push_back(face(normal, normal * half[axis], u, v));
    }
  }
  return faces;
}

MirrorPlane world_mirror_plane(const glm::mat4& model, const MirrorFace& face) {
  MirrorPlane plane;
  for (std::size_t i = 0; i < 4; ++i) {
    plane.corners_m[i] = glm::vec3(model * glm::vec4(face.corners_m[i], 1.0f));
  }
  const glm::vec3 normal = glm::normalize(glm::mat3(glm::inverseTranspose(model)) * face.normal);
  plane.plane = glm::vec4(normal, -glm::dot(normal, plane.corners_m[0]));
  return plane;
}

std::vector<MirrorPlane> object_mirror_planes(const SceneObject& object, std::size_t index,
                                              const glm::vec3& eye_m) {
  std::vector<MirrorPlane> planes;
  if (!(object.reflect > 0.0f)) return planes;
  const float on_plane_m = kEyeOnPlaneFraction * std::max(1.0f, glm::length(eye_m));
  for (const MirrorFace& face : object.mirror_faces) {
    MirrorPlane plane = world_mirror_plane(object.model, face);
    if (!(signed_distance_m(plane.plane, eye_m) > on_plane_m)) continue;
    plane.object_index = index;
    plane.reflect = object.reflect;
    planes.push_back(plane);
  }
  return planes;
}

std::vector<MirrorPlane> mirror_planes(const Scene& scene, const glm::vec3& eye_m) {
  std::vector<MirrorPlane> planes;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    std::vector<MirrorPlane> own = object_mirror_planes(scene.objects[i], i, eye_m);
    planes.insert(planes.end(), own.begin(), own.end());
  }
  return planes;
}

glm::mat4 reflection_matrix(const glm::vec4& plane) {
  const glm::vec3 n(plane);
  glm::mat4 m(1.0f);
  for (int column = 0; column < 3; ++column) {
    for (int row = 0; row < 3; ++row) m[column][row] -= 2.0f * n[row] * n[column];
  }
  m[3] = glm::vec4(-2.0f * plane.w * n, 1.0f);
  return m;
}

glm::vec3 eye_of_view(const glm::mat4& view) { return glm::vec3(glm::inverse(view)[3]); }

}  // namespace hatchlight::scene
