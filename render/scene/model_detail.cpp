#include "scene/model_detail.h"

#include <algorithm>
#include <chrono>

#include <spdlog/spdlog.h>

#include "scene/detail_budget.h"
#include "scene/model_cache.h"
#include "scene/model_detail_cache.h"
#include "scene/mesh_normals.h"
#include "scene/mesh_simplify.h"
#include "scene/model_hatch_coordinates.h"
#include "scene/scene_totals.h"

namespace hatchlight::scene {
namespace {

// World units per mesh unit at most: the largest of the model matrix's axis scales.
double largest_scale(const glm::mat4& model) {
  return std::max({glm::length(glm::vec3(model[0])), glm::length(glm::vec3(model[1])),
                   glm::length(glm::vec3(model[2]))});
}

void fit_object(SceneObject& object, const Camera& camera, int width_px, int height_px) {
  const auto start = std::chrono::steady_clock::now();
  const Aabb world =
      transform_bounds({object.mesh.bounds_min(), object.mesh.bounds_max()}, object.model);
  const DetailTarget target =
      detail_target(screen_coverage(world, camera, width_px, height_px), camera, height_px);
  const double per_unit = largest_scale(object.model);
  const double to_mesh = per_unit > 0.0 ? 1.0 / per_unit : 0.0;
  const std::uint64_t loaded = object.mesh.indices.size() / 3;
  const double drawn_error = target.drawn_error_m * to_mesh;
  const double caster_error = target.caster_error_m * to_mesh;
  const std::string cache_dir = model_cache_dir();
  const std::uint64_t key =
      fitted_meshes_key(object.mesh, target.drawn_triangles, drawn_error, caster_error);
  std::optional<FittedMeshes> fitted = read_fitted_meshes(cache_dir, key);
  const bool from_cache = fitted.has_value();
  if (!fitted) {
    fitted.emplace();
    SimplifiedMesh drawn = simplify_mesh(object.mesh, target.drawn_triangles, drawn_error);
    if (drawn.positions_only) {
      // Its creases and charts made again on what is left, as the file's were (model_loading.h).
      drawn.mesh =
          smooth_normals(drawn.mesh.positions(), drawn.mesh.indices, kDefaultCreaseAngleDeg);
      assign_hatch_coordinates(drawn.mesh, object.imported->strokes_per_m);
    }
    optimize_vertex_order(drawn.mesh);
    // The caster is made from the drawn mesh: what is left of its bound after the drawn one's
    // error keeps it within caster_error of the file's surface. (Made from the file instead, as
    // coarse as the whole pixel allows, it cast 2.5x fewer triangles for a 1.6 M scan, but its
    // z-fail caps stood off the drawn surface: tests/render/hard_cases_test.cpp's scan_mm and
    // teapot_open went past their bounds.)
    const double caster_left = std::max(0.0, caster_error - drawn.error);
    // Coarser than what is drawn, also where the file is already below the drawn budget.
    const std::uint64_t caster_triangles = std::max(
        kMinDrawnTriangles,
        std::min(target.caster_triangles,
                 std::uint64_t(double(drawn.mesh.indices.size() / 3) * kCasterTriangleShare)));
    fitted->caster = simplify_caster(drawn.mesh, caster_triangles, caster_left).mesh;
    optimize_vertex_order(fitted->caster);
    fitted->drawn = std::move(drawn.mesh);
    write_fitted_meshes(cache_dir, key, *fitted);
  }
  const Mesh& drawn = fitted->drawn;
  const Mesh& caster = fitted->caster;
  spdlog::info(
      "model {}: {} of {} triangles drawn (budget {}, within {:.2g} m), {} in its shadow caster; "
      "{} in {:.0f} ms",
      object.name, count_text(drawn.indices.size() / 3), count_text(loaded),
      count_text(target.drawn_triangles), target.drawn_error_m,
      count_text(caster.indices.size() / 3), from_cache ? "from the cache" : "fitted",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  object.loaded_triangles = loaded;
  object.mesh = std::move(fitted->drawn);
  object.caster_mesh = std::make_shared<const Mesh>(std::move(fitted->caster));
}

}  // namespace

void fit_models_to_view(Scene& scene, int width_px, int height_px) {
  if (scene.detail_px == glm::ivec2(width_px, height_px)) return;
  if (scene.detail_px) {
    throw SceneError(scene.source_path + ": models already fitted to another render size");
  }
  scene.detail_px = glm::ivec2(width_px, height_px);
  SceneTotals drawn;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    SceneObject& object = scene.objects[i];
    if (object.imported && mesh_simplification_available()) {
      fit_object(object, scene.camera, width_px, height_px);
    }
    const std::string counted = "object[" + std::to_string(i) + "] " + object.name;
    if (std::optional<std::string> over = drawn.add(counted, size_of(object.mesh))) {
      throw SceneError(scene.source_path + ": drawn at " + std::to_string(width_px) + "x" +
                       std::to_string(height_px) + ", " + *over);
    }
  }
}

SceneTriangles scene_triangles(const Scene& scene) {
  SceneTriangles triangles;
  for (const SceneObject& object : scene.objects) {
    const std::uint64_t drawn = object.mesh.indices.size() / 3;
    triangles.drawn += drawn;
    triangles.loaded += object.loaded_triangles > 0 ? object.loaded_triangles : drawn;
  }
  return triangles;
}

std::string triangles_field(const Scene& scene) {
  const SceneTriangles triangles = scene_triangles(scene);
  return std::to_string(triangles.drawn) + "/" + std::to_string(triangles.loaded);
}

}  // namespace hatchlight::scene
