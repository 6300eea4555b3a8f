#pragma once
// An [[object]] whose mesh comes from a model file (`model = "PATH"`) rather than a shape:
// reads its placement fields, loads the prepared model (model_loading.h) and places it. The
// scene file's reader (scene_file.cpp) hands over here once it sees `model`.
//
//   model = "bust.glb"         relative to the scene file, or absolute
//   fit_size_m = 1.2           scale so the largest extent is this (then `units` is ignored)
//   units = "mm"               "m" (default), "cm", "mm", "in"
//   up_axis = "z"              "y" (default) or "z": a z-up model is turned y-up
//   rotate_deg = [0, 90, 0]    about x, then y, then z (after the above)
//   rest_on_floor = true       its lowest point at y = translate_m.y
#include <string>

#include <glm/glm.hpp>

#include "control/util/toml_reader.h"
#include "scene/model_loading.h"
#include "scene/scene.h"
#include "scene/scene_totals.h"

namespace hatchlight::scene {

// Fills object.mesh, .model (translate_m and scale as the object's other fields gave them),
// .topology and .imported; counts the mesh into `totals`. Every failure is a SourceError at the
// model field: "SCENE:LINE: object[2].model: bust.glb: nothing to draw: ...".
void read_model_object(const util::TomlReader& fields, const std::string& scene_path,
                       const std::string& counted, const glm::vec3& translate_m, float scale,
                       SceneTotals& totals, SceneObject& object);

// The placement fields, typed (read_model_object reads them; tests place meshes directly).
struct ModelPlacement {
  float file_units_m = 1.0f;  // metres per file unit
  float fit_size_m = 0.0f;    // > 0: overrides file_units_m
  bool z_up = false;
  glm::vec3 rotate_deg{0.0f};
  bool rest_on_floor = false;
  float strokes_per_m = kDefaultStrokesPerM;
};

// The prepared mesh in metres, y up, with hatch coordinates; and the rotation and floor offset
// for the object's matrix: model = translate(translate_m + floor_offset) · rotate · scale.
struct PlacedModel {
  Mesh mesh;
  glm::mat4 rotation{1.0f};
  glm::vec3 floor_offset_m{0.0f};
};
// Takes the mesh (moved in by the scene reader: a big scan is not held twice).
PlacedModel place_model(Mesh prepared, const ModelPlacement& placement, float scale);

}  // namespace hatchlight::scene
