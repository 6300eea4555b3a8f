#pragma once
// The camera as one of the daemon's live inputs, reported as "camera.flashlight": frames from
// the configured source go through the flashlight tracker, and while the flashlight is on its
// direction becomes Position events for the mapping. Frames that are empty or malformed are
// dropped (said once per run of bad frames). A feed that stops is reported once and counts as
// absent; the light stays where the last good frame put it; when frames return it follows
// again. A source that cannot be opened (or that ended) is tried again every few seconds; one
// that has delivered nothing for 5 s is closed and opened afresh (a camera plugged back in).
// While the renderer's display is off the camera is closed (listed absent), opened on waking.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "camera/bad_frame_run.h"
#include "camera/camera_config.h"
#include "camera/camera_geometry.h"
#include "camera/feed_watchdog.h"
#include "camera/flashlight_tracker.h"
#include "camera/frame_source.h"
#include "inputd/live_inputs.h"

namespace hatchlight::inputd {

class CameraInput : public LiveInputs {
 public:
  using SourceOpener = std::function<std::unique_ptr<camera::FrameSource>()>;
  // `open` makes the source (throws std::runtime_error when it cannot); tests pass their own.
  CameraInput(const camera::CameraConfig& config, SourceOpener open, std::int64_t now_ns);

  void append_poll_fds(std::vector<pollfd>& fds) const override;
  std::vector<mapping::TimedInput> service(std::span<const pollfd> ready,
                                           std::int64_t now_ns) override;
  std::optional<std::int64_t> next_deadline_ns() const override;
  std::vector<control::DevicePresence> devices() const override;
  void set_quiet(bool quiet, std::int64_t now_ns) override;

  static constexpr const char* kDeviceName = "camera.flashlight";

 private:
  void try_open(std::int64_t now_ns);
  std::vector<mapping::TimedInput> take_frame(camera::FrameRead read, std::int64_t now_ns);
  void bad_frame(const std::string& why);

  camera::CameraConfig config_;
  SourceOpener open_;
  std::unique_ptr<camera::FrameSource> source_;
  camera::FlashlightTracker tracker_;
  camera::CameraGeometry geometry_;
  camera::FeedWatchdog watchdog_;
  std::int64_t next_open_ns_ = 0;         // while the source is closed
  std::int64_t lost_since_ns_ = 0;        // while the feed is lost
  bool warned_unopened_ = false;          // "cannot open" said once until it opens
  std::string closed_reason_;             // why the source is closed (its opener's error, its end)
  bool watch_from_next_service_ = false;  // just opened: the timeout starts at the next service
  camera::BadFrameRun bad_frames_;
  bool quiet_ = false;  // the display is off: the camera is closed, not retried
};

}  // namespace hatchlight::inputd
