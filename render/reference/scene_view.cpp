#include "reference/scene_view.h"

#include "scene/scene_controls.h"

#include <stdexcept>

namespace hatchlight::reference {

CameraView camera_view(const scene::Scene& scene, int width_px, int height_px) {
  CameraView camera;
  camera.width_px = width_px;
  camera.height_px = height_px;
  camera.view = scene.camera.view();
  camera.projection = scene.camera.projection(float(width_px) / float(height_px));
  return camera;
}

ReferenceLight reference_light(const scene::Scene& scene, const scene::LightControls& light) {
  ReferenceLight reference;
  reference.distance_m = float(light.distance_m);
  reference.pose = scene::light_pose(scene.light, light);
  reference.radius_m = float(light.radius_m);
  return reference;
}

ReferenceLight reference_light(const scene::Scene& scene, const control::ControlState& controls) {
  return reference_light(scene, scene::resolve_light_controls(controls));
}

SceneView open_scene_view(const SceneViewOptions& options) {
  SceneView view{scene::load_scene_file(scene::resolve_scene_path(options.scene)), {}, {}, {}};
  view.controls = scene::initial_controls(view.scene, options.set);
  view.camera = camera_view(view.scene, options.width_px, options.height_px);
  view.light = reference_light(view.scene, view.controls);
  return view;
}

}  // namespace hatchlight::reference
