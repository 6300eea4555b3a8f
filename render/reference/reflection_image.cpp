#include "reference/reflection_image.h"

#include <cmath>

#include "reference/parallel_tiles.h"
#include "reference/world_triangles.h"
#include "scene/mirror_planes.h"

namespace hatchlight::reference {
namespace {

constexpr int kReflectionTilePx = 16;
constexpr uint64_t kReflectionSeed = 0x4D6972726F726564ull;  // "Mirrored"
// A hit is on a face when its normal is within a fraction of a degree of the face's plane's.
constexpr float kOnFaceNormalCos = 0.999f;

}  // namespace

std::vector<float> reflection_visibility(const scene::Scene& scene, const CameraView& camera,
                                         std::span<const SurfaceHit> hits,
                                         const ReferenceLight& light,
                                         const LightSampling& sampling) {
  std::vector<float> values(hits.size(), kBackgroundVisibility);
  const glm::vec3 eye_m = scene::eye_of_view(camera.view);
  const std::vector<scene::MirrorPlane> planes = scene::mirror_planes(scene, eye_m);
  if (planes.empty()) return values;
  const WorldTriangles surfaces = collect_world_triangles(scene, [](const auto&) { return true; });
  const Bvh bvh(surfaces.triangles);
  const LightVisibility shadows = scene_casters(scene);
  const float offset_m = shadow_ray_offset_m(scene);
  for_each_tile(camera.width_px, camera.height_px, kReflectionTilePx, [&](const TileRect& tile) {
    for (int j = tile.y_begin; j < tile.y_end; ++j) {
      for (int i = tile.x_begin; i < tile.x_end; ++i) {
        const size_t pixel = size_t(j) * size_t(camera.width_px) + size_t(i);
        const SurfaceHit& hit = hits[pixel];
        if (hit.object == kNoObject) continue;
        for (const scene::MirrorPlane& plane : planes) {
          const glm::vec3 normal(plane.plane);
          if (plane.object_index != size_t(hit.object) ||
              glm::dot(hit.normal, normal) < kOnFaceNormalCos) {
            continue;
          }
          const glm::vec3 incoming = hit.point_m - eye_m;
          const glm::vec3 direction = incoming - 2.0f * glm::dot(incoming, normal) * normal;
          const Ray ray{hit.point_m + offset_m * normal, direction, 0.0f,
                        std::numeric_limits<float>::max()};
          const Hit seen = bvh.closest_hit(ray);
          if (!seen) break;
          const Triangle& t = surfaces.triangles[seen.triangle];
          const glm::vec3 point_m =
              seen.barycentric.x * t.a + seen.barycentric.y * t.b + seen.barycentric.z * t.c;
          glm::vec3 seen_normal = glm::cross(t.b - t.a, t.c - t.a);
          const float length = glm::length(seen_normal);
          seen_normal = length > 0.0f && std::isfinite(length) ? seen_normal / length : -direction;
          if (glm::dot(seen_normal, direction) > 0.0f) seen_normal = -seen_normal;  // facing it
          const size_t object = surfaces.object_index[seen.triangle];
          values[pixel] = scene.objects[object].receives_shadow
                              ? shadows.visibility(point_m, seen_normal, light, sampling,
                                                   kReflectionSeed ^ pixel)
                              : 1.0f;
          break;
        }
      }
    }
  });
  return values;
}

std::vector<float> reflection_visibility(const scene::Scene& scene, const CameraView& camera,
                                         const ReferenceLight& light,
                                         const LightSampling& sampling) {
  return reflection_visibility(scene, camera, visible_surfaces(scene, camera), light, sampling);
}

}  // namespace hatchlight::reference
