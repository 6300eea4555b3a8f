#include "kiosk/scene_load.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "control/util/monotonic_clock.h"
#include "kiosk/exhibit.h"
#include "npr/style_file.h"
#include "scene/model_detail.h"
#include "scene/scene_controls.h"

namespace hatchlight::app {

SceneLoad::SceneLoad(std::string scene_name, std::vector<std::string> overrides, int width_px,
                     int height_px)
    : scene_name_(std::move(scene_name)),
      width_px_(width_px),
      height_px_(height_px),
      ready_fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (!ready_fd_.valid()) {
    throw std::runtime_error(std::string("scene load: eventfd: ") + std::strerror(errno));
  }
  std::packaged_task<Read(const std::string&, const std::vector<std::string>&)> read_scene(
      [width_px, height_px](const std::string& name, const std::vector<std::string>& set) {
        Read result{scene::load_scene_file(scene::resolve_scene_path(name)), {}, {}, {}};
        // Models simplified to the screen's size here, off the frame loop, before the
        // techniques' preparation reads their caster meshes.
        scene::fit_models_to_view(result.scene, width_px, height_px);
        result.styles = npr::load_shipped_styles();
        result.controls =
            scene::initial_controls(result.scene, set, styled_controls(result.styles));
        result.prepared = frame::prepare_scene(result.scene, result.styles);
        return result;
      });
  reading_ = read_scene.get_future();
  worker_ = std::jthread([task = std::move(read_scene), name = scene_name_,
                          set = std::move(overrides), fd = ready_fd_.get()]() mutable {
    task(name, set);  // an exception is kept in the future for step()
    const std::uint64_t one = 1;
    (void)!write(fd, &one, sizeof one);
  });
}

SceneLoad::~SceneLoad() = default;

bool SceneLoad::reading() const {
  return reading_.valid() &&
         reading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
}

bool SceneLoad::step() {
  const std::uint64_t start_ns = control::monotonic_ns();
  const bool done = next_piece();
  longest_step_ms_ = std::max(longest_step_ms_, double(control::monotonic_ns() - start_ns) / 1e6);
  return done;
}

bool SceneLoad::next_piece() {
  if (!read_) {
    if (reading()) return false;
    std::uint64_t count = 0;
    (void)!read(ready_fd_.get(), &count, sizeof count);
    read_.emplace(reading_.get());  // rethrows the worker's error
    return false;
  }
  if (!renderer_) {
    renderer_ =
        std::make_unique<frame::Renderer>(std::move(read_->scene), width_px_, height_px_,
                                          std::move(read_->styles), std::move(read_->prepared));
    return false;
  }
  return renderer_->warm_up_next_technique(read_->controls);
}

}  // namespace hatchlight::app
