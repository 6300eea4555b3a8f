#include "reference/visibility_image.h"

#include <algorithm>
#include <cmath>

#include "reference/parallel_tiles.h"
#include "reference/world_triangles.h"

namespace hatchlight::reference {
namespace {

constexpr int kTilePx = 16;
// Mixed into each pixel's sample seed so that a reference is reproducible run to run.
constexpr uint64_t kSampleSeed = 0x48617463686C6974ull;  // "Hatchlit"

glm::vec3 unproject(const glm::dmat4& inverse_view_projection, double x, double y, double z) {
  const glm::dvec4 world = inverse_view_projection * glm::dvec4(x, y, z, 1.0);
  return glm::vec3(glm::dvec3(world) / world.w);
}

// The camera ray through the centre of pixel (i, j), j from the bottom row, near to far plane.
Ray pixel_ray(const glm::dmat4& inverse_view_projection, const CameraView& camera, int i, int j) {
  const double x = (i + 0.5) / camera.width_px * 2.0 - 1.0;
  const double y = (j + 0.5) / camera.height_px * 2.0 - 1.0;
  const glm::vec3 near_m = unproject(inverse_view_projection, x, y, -1.0);
  const glm::vec3 far_m = unproject(inverse_view_projection, x, y, 1.0);
  return Ray{near_m, far_m - near_m, 0.0f, 1.0f};
}

glm::dmat4 inverse_view_projection(const CameraView& camera) {
  return glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
}

glm::vec3 geometric_normal(const Triangle& t, const glm::vec3& fallback) {
  const glm::vec3 n = glm::cross(t.b - t.a, t.c - t.a);
  const float length = glm::length(n);
  return length > 0.0f && std::isfinite(length) ? n / length : fallback;
}

}  // namespace

float shadow_ray_offset_m(const scene::Scene& scene) {
  const scene::Aabb box = scene.bounds(true, true);
  const glm::vec3 farthest = glm::max(glm::abs(box.min_m), glm::abs(box.max_m));
  const float scale_m =
      std::max({glm::length(box.max_m - box.min_m), farthest.x, farthest.y, farthest.z});
  return kShadowRayOffsetPerSceneScale *
         (std::isfinite(scale_m) && scale_m > 0.0f ? scale_m : 1.0f);
}

std::vector<SurfaceHit> visible_surfaces(const scene::Scene& scene, const CameraView& camera) {
  const WorldTriangles visible = collect_world_triangles(scene, [](const auto&) { return true; });
  const Bvh surfaces(visible.triangles);
  const SpriteCutOuts cut_outs(scene, visible);
  const Bvh::AcceptHit opaque = [&](uint32_t triangle, const glm::vec3& barycentric) {
    return cut_outs.opaque(triangle, barycentric);
  };
  const glm::dmat4 unprojection = inverse_view_projection(camera);
  std::vector<SurfaceHit> hits(size_t(camera.width_px) * size_t(camera.height_px));
  for_each_tile(camera.width_px, camera.height_px, kTilePx, [&](const TileRect& tile) {
    for (int j = tile.y_begin; j < tile.y_end; ++j) {
      for (int i = tile.x_begin; i < tile.x_end; ++i) {
        const Ray ray = pixel_ray(unprojection, camera, i, j);
        const Hit hit =
            cut_outs.empty() ? surfaces.closest_hit(ray) : surfaces.closest_hit(ray, opaque);
        if (!hit) continue;
        const Triangle& surface = visible.triangles[hit.triangle];
        SurfaceHit& out = hits[size_t(j) * size_t(camera.width_px) + size_t(i)];
        out.object = int32_t(visible.object_index[hit.triangle]);
        out.point_m = hit.barycentric.x * surface.a + hit.barycentric.y * surface.b +
                      hit.barycentric.z * surface.c;
        out.normal = geometric_normal(surface, -glm::normalize(ray.direction));
      }
    }
  });
  return hits;
}

LightVisibility scene_casters(const scene::Scene& scene) {
  const WorldTriangles casters =
      collect_world_triangles(scene, [](const scene::SceneObject& o) { return o.casts_shadow; });
  return LightVisibility(casters.triangles, shadow_ray_offset_m(scene),
                         SpriteCutOuts(scene, casters));
}

std::vector<float> surface_visibility(const scene::Scene& scene, const LightVisibility& shadows,
                                      std::span<const SurfaceHit> hits, int width_px,
                                      const ReferenceLight& light, const LightSampling& sampling) {
  std::vector<float> values(hits.size(), kBackgroundVisibility);
  for_each_tile(width_px, int(hits.size() / size_t(width_px)), kTilePx, [&](const TileRect& tile) {
    for (int j = tile.y_begin; j < tile.y_end; ++j) {
      for (int i = tile.x_begin; i < tile.x_end; ++i) {
        const size_t pixel = size_t(j) * size_t(width_px) + size_t(i);
        if (hits[pixel].object == kNoObject) continue;
        const SurfaceHit& hit = hits[pixel];
        values[pixel] =
            scene.objects[size_t(hit.object)].receives_shadow
                ? shadows.visibility(hit.point_m, hit.normal, light, sampling, kSampleSeed ^ pixel)
                : 1.0f;
      }
    }
  });
  return values;
}

std::vector<float> render_visibility(const scene::Scene& scene, const CameraView& camera,
                                     const ReferenceLight& light, const LightSampling& sampling) {
  return surface_visibility(scene, scene_casters(scene), visible_surfaces(scene, camera),
                            camera.width_px, light, sampling);
}

}  // namespace hatchlight::reference
