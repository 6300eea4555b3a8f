#include "kiosk/plate_feed.h"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "camera/camera_plugin.h"
#include "camera/frame_check.h"
#include "control/util/monotonic_clock.h"
#include "reference/scene_view.h"

namespace hatchlight::app {
namespace {

// No frame for this long: the plate is lost (said once); the last one stays on screen.
constexpr std::int64_t kPlateLossTimeoutNs = 1'000'000'000;

std::unique_ptr<camera::FrameSource> open_plate_source(const scene::Scene& scene) {
  if (!scene.plate)
    throw std::runtime_error(scene.source_path + ": mode=mixed needs a [mixed] table with a plate");
  if (scene.plate->camera) {
    // The libcamera plugin, loaded now; absent or unusable, the error says why and the kiosk
    // shows the hatched scene.
    try {
      return camera::open_camera_plugin(hl_camera_settings{.camera_id = "",
                                                           .width_px = scene.plate->camera->x,
                                                           .height_px = scene.plate->camera->y});
    } catch (const camera::CameraPluginUnavailable& error) {
      throw std::runtime_error(scene.source_path + ": [mixed] camera absent: " + error.what());
    }
  }
  // A recording: the file plugin (OpenCV videoio), loaded now, so a scene without a plate never
  // maps videoio and its codecs.
  try {
    return camera::open_camera_file_plugin(
        hl_camera_file_settings{.path = scene.plate->path.c_str(),
                                .frames_per_s = scene.plate->frames_per_s.value_or(0.0),
                                .loop = scene.plate->loop ? 1 : 0});
  } catch (const camera::CameraPluginUnavailable& error) {
    throw std::runtime_error(scene.source_path + ": [mixed] plate absent: " + error.what());
  }
}

}  // namespace

// The first frame is due within the timeout from when the source is open, not from `now_ns`:
// opening a recording loads the file plugin (videoio and its codecs, half a second and more on a
// loaded board), and a loss reported before a frame was due would be false.
PlateFeed::PlateFeed(const scene::Scene& scene, float view_aspect, std::int64_t now_ns)
    : scene_(scene),
      source_(open_plate_source(scene)),
      compositor_(scene, view_aspect),
      watchdog_(kPlateLossTimeoutNs, std::max(now_ns, std::int64_t(control::monotonic_ns()))) {
  spdlog::info("mixed reality: plate from {}", source_->description());
}

bool PlateFeed::service(std::span<const pollfd> ready, const control::ControlState& controls,
                        frame::Renderer& renderer, std::int64_t now_ns) {
  bool plate_set = false;
  const bool readable = std::any_of(ready.begin(), ready.end(), [&](const pollfd& fd) {
    return fd.fd == source_->fd() && (fd.revents & POLLIN) != 0;
  });
  if (readable) {
    camera::FrameRead read = source_->read();
    if (read.status == camera::FrameRead::Status::Frame) {
      if (std::optional<std::string> problem = camera::frame_problem(read.frame.bgr)) {
        drop_frame(*problem);
      } else {
        try {
          renderer.set_plate(
              compositor_.composite(read.frame.bgr, reference::reference_light(scene_, controls)));
          plate_set = true;
          if (const std::optional<std::int64_t> bad = bad_frames_.good()) {
            spdlog::info("mixed reality: good plate frames again after {} bad", *bad);
          }
          if (watchdog_.good_frame(now_ns) == camera::FeedWatchdog::Change::Regained) {
            spdlog::info("mixed reality: plate frames again from {}", source_->description());
          }
        } catch (const std::invalid_argument& error) {
          drop_frame(error.what());
        }
      }
    } else if (read.status != camera::FrameRead::Status::NotReady) {
      drop_frame(read.error);
    }
  }
  if (watchdog_.check(now_ns) == camera::FeedWatchdog::Change::Lost) {
    spdlog::warn("mixed reality: no plate frame for {} ms from {}; keeping the last plate",
                 kPlateLossTimeoutNs / 1'000'000, source_->description());
  }
  return plate_set;
}

bool PlateFeed::next(const control::ControlState& controls, frame::Renderer& renderer,
                     int timeout_ms) {
  pollfd fd{source_->fd(), POLLIN, 0};
  if (poll(&fd, 1, timeout_ms) <= 0) fd.revents = 0;
  return service({&fd, 1}, controls, renderer, std::int64_t(control::monotonic_ns()));
}

void PlateFeed::drop_frame(const std::string& why) {
  if (bad_frames_.dropped()) {
    spdlog::warn("mixed reality: plate frame dropped ({}); keeping the last good plate", why);
  }
}

}  // namespace hatchlight::app
