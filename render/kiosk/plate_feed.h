#pragma once
// Mixed reality's camera plate in a rendering command: frames from the scene's [mixed] source
// (a video file or image sequence, paced like a live camera) → checked → composited
// (mr::PlateCompositor) → handed to the renderer. A bad frame is dropped and the last good
// plate stays; a feed that stops is said once, and its return once; the light and the last
// plate stay meanwhile.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <poll.h>

#include "camera/bad_frame_run.h"
#include "camera/feed_watchdog.h"
#include "camera/frame_source.h"
#include "control/control_state.h"
#include "frame/renderer.h"
#include "mr/plate_compositor.h"

namespace hatchlight::app {

class PlateFeed {
 public:
  // Opens the scene's plate source; throws std::runtime_error naming it when it cannot.
  PlateFeed(const scene::Scene& scene, float view_aspect, std::int64_t now_ns);

  void append_poll_fds(std::vector<pollfd>& fds) const {
    fds.push_back({source_->fd(), POLLIN, 0});
  }
  // After poll(): reads a waiting frame and, when it is good, composites it with the light of
  // `controls` and sets it on `renderer`. True when a new plate was set.
  bool service(std::span<const pollfd> ready, const control::ControlState& controls,
               frame::Renderer& renderer, std::int64_t now_ns);
  // The offline path (hatchlight render): waits up to `timeout_ms` for the next frame.
  bool next(const control::ControlState& controls, frame::Renderer& renderer, int timeout_ms);
  // When the watchdog next needs looking at (loss timeout), for poll()'s timeout.
  std::optional<std::int64_t> deadline_ns() const { return watchdog_.deadline_ns(); }
  bool live() const { return watchdog_.live(); }

 private:
  void drop_frame(const std::string& why);

  const scene::Scene& scene_;
  std::unique_ptr<camera::FrameSource> source_;
  mr::PlateCompositor compositor_;
  camera::FeedWatchdog watchdog_;
  camera::BadFrameRun bad_frames_;
};

}  // namespace hatchlight::app
