#pragma once
// A scene loaded beside the one on screen, so a reload (SIGHUP) never stops the frames: the old
// scene keeps drawing and answering the knobs while the new one is read and made ready.
//
// Two halves. The CPU half (the scene file read and checked against the scene totals, its
// meshes made, the controls and styles read, the styles' tonal art maps drawn, the volume
// technique's edge adjacency built: shadows::prepare_scene) runs on a worker
// thread of its own, which says it is done through an eventfd the kiosk loop polls beside its other
// descriptors. The GL half stays on the loop's thread, which owns the context: step() does one
// piece per turn of the loop (the renderer's uploads and pass programs, then one technique's
// first run on stand-in triangles, whose shaders compile: ~0.1 s on llvmpipe whatever the new
// scene's size), so a reply waits at most one piece. The new scene is first drawn in full by
// its own first frame, after the switch.
//
// Destroying a load that is still reading waits for its worker (a scene within the totals is
// read in seconds); the worker touches only what it owns and the eventfd, which outlive it.
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "control/control_state.h"
#include "control/util/unique_fd.h"
#include "frame/renderer.h"
#include "npr/style.h"
#include "scene/scene.h"

namespace hatchlight::app {

class SceneLoad {
 public:
  // Starts the worker at once. `scene_name`: a name under scenes/ or a path.
  SceneLoad(std::string scene_name, std::vector<std::string> overrides, int width_px,
            int height_px);
  ~SceneLoad();
  SceneLoad(const SceneLoad&) = delete;
  SceneLoad& operator=(const SceneLoad&) = delete;

  // Readable once the worker is done (poll it; step() takes the result and clears it).
  int ready_fd() const { return ready_fd_.get(); }
  // True while the worker still reads: step() would return at once, the loop may sleep.
  bool reading() const;

  // Does the next GL piece, never waiting for the worker (false while it still reads); true
  // once the renderer is complete. Throws std::exception (the worker's scene file or control
  // error, with a message for the user); the caller keeps the old scene.
  bool step();
  const std::string& scene_name() const { return scene_name_; }
  // The longest step() so far: what a reply waited for the load at most.
  double longest_step_ms() const { return longest_step_ms_; }
  // After step() returned true.
  std::unique_ptr<frame::Renderer> take_renderer() { return std::move(renderer_); }
  control::ControlState take_controls() { return std::move(read_->controls); }

 private:
  // What the worker makes: everything of the new scene that needs no GL.
  struct Read {
    scene::Scene scene;
    control::ControlState controls;
    std::vector<npr::Style> styles;
    frame::PreparedScene prepared;
  };

  bool next_piece();  // step()'s work

  std::string scene_name_;
  int width_px_;
  int height_px_;
  control::UniqueFd ready_fd_;
  std::future<Read> reading_;
  std::optional<Read> read_;  // taken from reading_ by the loop's thread
  std::unique_ptr<frame::Renderer> renderer_;
  double longest_step_ms_ = 0.0;
  std::jthread worker_;  // last: joined first, while everything it uses still exists
};

}  // namespace hatchlight::app
