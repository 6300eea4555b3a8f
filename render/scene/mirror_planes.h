#pragma once
// Mirrors: the faces a plane, disc or box reflects in, their planes in world space as the camera
// sees them, and the reflection about a plane. Pure: glm only, no GL.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "scene/mirror_face.h"
#include "scene/scene.h"

namespace hatchlight::scene {

// The most mirror planes a scene may show: each is a G-buffer, a visibility and an ink pass of
// its own (a box's faces towards the camera are one each).
inline constexpr std::size_t kMaxMirrorPlanes = 4;

// The faces of each shape that can be a mirror, in its own space (procedural.h's geometry).
std::vector<MirrorFace> plane_mirror_faces(float size_x_m, float size_z_m);  // one, facing +y
std::vector<MirrorFace> disc_mirror_faces(float radius_m);                   // one, facing +y
std::vector<MirrorFace> box_mirror_faces(const glm::vec3& size_m);           // six, outwards

struct MirrorPlane {
  std::size_t object_index = 0;
  float reflect = 0.0f;
  // dot(plane.xyz, p) + plane.w: the signed distance in metres of world point p, positive on
  // the reflecting side; xyz unit.
  glm::vec4 plane{0.0f, 1.0f, 0.0f, 0.0f};
  std::array<glm::vec3, 4> corners_m{};  // the face's corners, world space
};

inline float signed_distance_m(const glm::vec4& plane, const glm::vec3& point_m) {
  return glm::dot(glm::vec3(plane), point_m) + plane.w;
}

// The face in world space through `model` (normals by the inverse transpose).
MirrorPlane world_mirror_plane(const glm::mat4& model, const MirrorFace& face);

// The planes of `object` (scene index `index`) that an eye at eye_m sees the front of: the eye
// strictly on the reflecting side. An eye on the plane or behind it sees no reflection.
std::vector<MirrorPlane> object_mirror_planes(const SceneObject& object, std::size_t index,
                                              const glm::vec3& eye_m);
// The same for every object of the scene, in object order.
std::vector<MirrorPlane> mirror_planes(const Scene& scene, const glm::vec3& eye_m);

// The reflection about `plane` (world to world, determinant −1): p ↦ p − 2 (n·p + d) n.
glm::mat4 reflection_matrix(const glm::vec4& plane);

// The eye position of a view matrix (world space).
glm::vec3 eye_of_view(const glm::mat4& view);

}  // namespace hatchlight::scene
