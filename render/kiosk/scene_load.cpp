#include "kiosk/scene_load.h"

#include "npr/style_file.h"
#include "scene/scene_controls.h"

namespace hatchlight::app {

SceneLoad::SceneLoad(std::string scene_name, std::vector<std::string> overrides, int width_px,
                     int height_px)
    : scene_name_(std::move(scene_name)),
      overrides_(std::move(overrides)),
      width_px_(width_px),
      height_px_(height_px) {}

bool SceneLoad::step() {
  if (!scene_) {
    scene_ = scene::load_scene_file(scene::resolve_scene_path(scene_name_));
    controls_ = scene::initial_controls(*scene_, overrides_);
    return false;
  }
  if (!renderer_) {
    renderer_ = std::make_unique<frame::Renderer>(std::move(*scene_), width_px_, height_px_,
                                                  npr::load_shipped_styles());
    return false;
  }
  return renderer_->warm_up_next_technique(*controls_);
}

}  // namespace hatchlight::app
