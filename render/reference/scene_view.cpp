#include "reference/scene_view.h"

#include <stdexcept>

namespace hatchlight::reference {

control::ChangeSet apply_assignment_tokens(control::ControlState& state,
                                           const std::vector<std::string>& tokens,
                                           const std::string& origin) {
  control::Update update;
  for (const std::string& token : tokens) {
    control::Result<control::Assignment> assignment = control::parse_assignment(token);
    if (!assignment) {
      throw std::runtime_error(origin + ": " + assignment.error().field + ": " +
                               assignment.error().message);
    }
    update.push_back(assignment.value());
  }
  control::Result<control::ChangeSet> changes = state.apply(update);
  if (!changes) {
    throw std::runtime_error(origin + ": " + changes.error().field + ": " +
                             changes.error().message);
  }
  return changes.value();
}

CameraView camera_view(const scene::Scene& scene, int width_px, int height_px) {
  CameraView camera;
  camera.width_px = width_px;
  camera.height_px = height_px;
  camera.view = scene.camera.view();
  camera.projection = scene.camera.projection(float(width_px) / float(height_px));
  return camera;
}

ReferenceLight reference_light(const scene::Scene& scene, const control::ControlState& controls) {
  ReferenceLight light;
  light.distance_m = float(controls.number("light.distance"));
  light.pose = scene::light_pose(scene.light, float(controls.number("light.azimuth")),
                                 float(controls.number("light.elevation")), light.distance_m);
  light.radius_m = float(controls.number("light.radius"));
  return light;
}

SceneView open_scene_view(const SceneViewOptions& options) {
  SceneView view{scene::load_scene_file(scene::resolve_scene_path(options.scene)), {}, {}, {}};
  control::Result<control::ChangeSet> initial = view.controls.apply(view.scene.initial_controls);
  if (!initial) {
    throw std::runtime_error(view.scene.source_path + ": controls." + initial.error().field +
                             ": " + initial.error().message);
  }
  apply_assignment_tokens(view.controls, options.set, "--set");
  view.camera = camera_view(view.scene, options.width_px, options.height_px);
  view.light = reference_light(view.scene, view.controls);
  return view;
}

}  // namespace hatchlight::reference
