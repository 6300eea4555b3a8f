#include "scene/model_object.h"

#include <filesystem>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "scene/mesh_simplify.h"
#include "scene/model_hatch_coordinates.h"

namespace hatchlight::scene {
namespace {

using util::Range;

constexpr Range<float> kFitSizeM{1e-4f, 1e4f};
constexpr Range<float> kModelStrokesPerM{1e-6f, 1e4f};
constexpr float kRotateLimitDeg = 3600.0f;

float units_m(const util::TomlReader& fields, const std::string& units) {
  if (units == "m") return 1.0f;
  if (units == "cm") return 0.01f;
  if (units == "mm") return 0.001f;
  if (units == "in") return 0.0254f;
  fields.fail(fields.node("units"), "units", "expected \"m\", \"cm\", \"mm\" or \"in\"");
}

// z up to y up: a right-handed quarter turn about x, (x, y, z) -> (x, z, -y).
glm::vec3 z_up_to_y_up(const glm::vec3& v) { return {v.x, v.z, -v.y}; }

}  // namespace

PlacedModel place_model(Mesh prepared, const ModelPlacement& placement, float scale) {
  PlacedModel placed;
  placed.mesh = std::move(prepared);
  float metres_per_unit = placement.file_units_m;
  if (placement.fit_size_m > 0.0f) {
    const glm::vec3 extent = placed.mesh.bounds_max() - placed.mesh.bounds_min();
    const float largest = std::max({extent.x, extent.y, extent.z});
    metres_per_unit = largest > 0.0f ? placement.fit_size_m / largest : 1.0f;
  }
  for (Vertex& vertex : placed.mesh.vertices) {
    if (placement.z_up) {
      vertex.position_m = z_up_to_y_up(vertex.position_m);
      vertex.normal = z_up_to_y_up(vertex.normal);
    }
    vertex.position_m *= metres_per_unit;
  }
  if (placement.z_up) {
    // The cached charts fell back on the file's y; this object's up is its z (y by now).
    assign_hatch_coordinates(placed.mesh, placement.strokes_per_m);
  } else {
    // The cached charts are isometric at a stroke per file unit, and scale with the model.
    for (Vertex& vertex : placed.mesh.vertices) {
      vertex.hatch_uv *= metres_per_unit * placement.strokes_per_m;
    }
  }
  const glm::vec3 r = glm::radians(placement.rotate_deg);
  placed.rotation = glm::rotate(glm::mat4(1.0f), r.z, {0, 0, 1}) *
                    glm::rotate(glm::mat4(1.0f), r.y, {0, 1, 0}) *
                    glm::rotate(glm::mat4(1.0f), r.x, {1, 0, 0});
  if (placement.rest_on_floor) {
    float lowest = std::numeric_limits<float>::max();
    const glm::mat4 turned = placed.rotation * glm::scale(glm::mat4(1.0f), glm::vec3(scale));
    for (const Vertex& vertex : placed.mesh.vertices) {
      lowest = std::min(lowest, (turned * glm::vec4(vertex.position_m, 1.0f)).y);
    }
    placed.floor_offset_m = {0.0f, -lowest, 0.0f};
  }
  return placed;
}

void read_model_object(const util::TomlReader& fields, const std::string& scene_path,
                       const std::string& counted, const glm::vec3& translate_m, float scale,
                       SceneTotals& totals, SceneObject& object) {
  std::string written;
  fields.non_empty_text("model", written);
  const toml::node* at = fields.node("model");
  ModelPlacement placement;
  std::string units = "m";
  fields.text("units", units);
  placement.file_units_m = units_m(fields, units);
  fields.number("fit_size_m", kFitSizeM, placement.fit_size_m);
  std::string up_axis = "y";
  fields.text("up_axis", up_axis);
  if (up_axis != "y" && up_axis != "z") {
    fields.fail(fields.node("up_axis"), "up_axis", "expected \"y\" or \"z\"");
  }
  placement.z_up = up_axis == "z";
  fields.vec3("rotate_deg", kRotateLimitDeg, placement.rotate_deg);
  fields.boolean("rest_on_floor", placement.rest_on_floor);
  fields.number("strokes_per_m", kModelStrokesPerM, placement.strokes_per_m);
  fields.reject_unknown();  // a misspelt field fails before a big file is read

  std::filesystem::path path(written);
  if (path.is_relative()) path = std::filesystem::path(scene_path).parent_path() / path;
  auto fail = [&](const std::string& message) {
    fields.fail(at, "model", written + ": " + message);
  };
  auto prepared = load_prepared_model(path.string(), ModelLoadOptions{});
  if (!prepared) fail(prepared.error());
  const CachedModel& model = prepared.value().model;
  PlacedModel placed = place_model(std::move(prepared.value().model.mesh), placement, scale);
  // A model is fitted to the view later (model_detail.h), where the caps apply to what is drawn.
  const std::optional<std::string> over =
      mesh_simplification_available()
          ? totals.add_loaded_model(counted, placed.mesh.indices.size() / 3)
          : totals.add(counted, size_of(placed.mesh));
  if (over) fail(*over);
  const std::string name = path.filename().string();
  spdlog::info("model {}: {}; {} triangles, {} in {:.0f} ms", name, describe_repair(model.repair),
               count_text(placed.mesh.indices.size() / 3),
               prepared.value().from_cache ? "from the cache" : "prepared",
               prepared.value().seconds * 1e3);
  object.mesh = std::move(placed.mesh);
  object.model = glm::translate(glm::mat4(1.0f), translate_m + placed.floor_offset_m) *
                 placed.rotation * glm::scale(glm::mat4(1.0f), glm::vec3(scale));
  object.topology = model.repair.topology;
  object.imported = ModelSummary{path.string(), model.repair, prepared.value().from_cache,
                                 prepared.value().seconds, placement.strokes_per_m};
}

}  // namespace hatchlight::scene
