#pragma once
// What `hatchlight reference` and `hatchlight export` set up the way `hatchlight render` does,
// without GL: the scene, the control state (defaults ← the scene's [controls] ← --set), and
// from them the camera and the light.
#include <string>
#include <vector>

#include "control/control_state.h"
#include "reference/visibility_image.h"
#include "scene/scene.h"

namespace hatchlight::reference {

struct SceneViewOptions {
  std::string scene = "default";  // name or .toml file
  std::vector<std::string> set;   // K=V
  int width_px = 1280;
  int height_px = 720;
};

struct SceneView {
  scene::Scene scene;
  control::ControlState controls;
  CameraView camera;
  ReferenceLight light;
};

// Throws std::runtime_error (scene or control errors) naming the file, key or token.
SceneView open_scene_view(const SceneViewOptions& options);

// The camera and light that the controls put into `scene`, as the renderer computes them.
CameraView camera_view(const scene::Scene& scene, int width_px, int height_px);
ReferenceLight reference_light(const scene::Scene& scene, const scene::LightControls& light);
// The same for the light.* controls of `controls` (scene::resolve_light_controls).
ReferenceLight reference_light(const scene::Scene& scene, const control::ControlState& controls);

}  // namespace hatchlight::reference
