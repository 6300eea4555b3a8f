#pragma once
// A scene loaded beside the one on screen, a piece per turn of the kiosk loop, so a reload
// (SIGHUP) never stops the frames: the old scene keeps drawing and answering the knobs while
// the new one is read, uploaded and has each technique's programs compiled. The longest
// piece is one technique's first run (its shader compiles): ~0.1-0.3 s on llvmpipe.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/control_state.h"
#include "frame/renderer.h"
#include "scene/scene.h"

namespace hatchlight::app {

class SceneLoad {
 public:
  SceneLoad(std::string scene_name, std::vector<std::string> overrides, int width_px,
            int height_px);

  // Does the next piece; true once the renderer is complete. Throws std::exception (a scene
  // file or control error) with a message for the user; the caller keeps the old scene.
  bool step();
  const std::string& scene_name() const { return scene_name_; }
  // After step() returned true.
  std::unique_ptr<frame::Renderer> take_renderer() { return std::move(renderer_); }
  control::ControlState take_controls() { return std::move(*controls_); }

 private:
  std::string scene_name_;
  std::vector<std::string> overrides_;
  int width_px_;
  int height_px_;
  std::optional<scene::Scene> scene_;
  std::optional<control::ControlState> controls_;
  std::unique_ptr<frame::Renderer> renderer_;
};

}  // namespace hatchlight::app
