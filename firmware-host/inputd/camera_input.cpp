#include "inputd/camera_input.h"

#include <stdexcept>

#include <spdlog/spdlog.h>

#include "camera/frame_check.h"
#include "camera/light_inputs.h"

namespace hatchlight::inputd {

namespace {
// How often to try again to open a camera that was absent, busy or ended.
constexpr std::int64_t kReopenIntervalNs = 2'000'000'000;
// A feed lost this long is closed and opened afresh: a USB camera pulled and plugged back in
// is a new device to libcamera, and the old handle never delivers again.
constexpr std::int64_t kReopenAfterLossNs = 5'000'000'000;
constexpr std::int64_t kNsPerMs = 1'000'000;
}  // namespace

CameraInput::CameraInput(const camera::CameraConfig& config, SourceOpener open, std::int64_t now_ns)
    : config_(config),
      open_(std::move(open)),
      tracker_(config.tracker),
      geometry_(config.intrinsics, config.pose),
      watchdog_(config.loss_timeout_ms * kNsPerMs, now_ns) {
  try_open(now_ns);
}

void CameraInput::try_open(std::int64_t now_ns) {
  try {
    source_ = open_();
    spdlog::info("inputd: {} on {}", kDeviceName, source_->description());
    warned_unopened_ = false;
    // The first frame is due within the timeout from the first service after opening, not from
    // `now_ns`: opening can take longer than the timeout (libcamera's start, a loaded machine),
    // and a loss reported before a frame was due would be false.
    watch_from_next_service_ = true;
  } catch (const std::runtime_error& error) {
    closed_reason_ = error.what();
    if (!warned_unopened_) {
      spdlog::warn("inputd: {} absent ({}); trying again every {} s", kDeviceName, error.what(),
                   kReopenIntervalNs / 1'000'000'000);
      warned_unopened_ = true;
    }
    next_open_ns_ = now_ns + kReopenIntervalNs;
  }
}

void CameraInput::append_poll_fds(std::vector<pollfd>& fds) const {
  if (source_) fds.push_back({source_->fd(), POLLIN, 0});
}

std::vector<mapping::TimedInput> CameraInput::service(std::span<const pollfd> ready,
                                                      std::int64_t now_ns) {
  std::vector<mapping::TimedInput> out;
  if (quiet_) return out;
  if (!source_) {
    if (now_ns >= next_open_ns_) try_open(now_ns);
    return out;
  }
  if (watch_from_next_service_) {
    // A feed already lost (reopened after a loss) stays lost, and said so once, until a frame.
    if (watchdog_.live()) watchdog_.good_frame(now_ns);
    watch_from_next_service_ = false;
  }
  if (!ready.empty() && ready.front().revents != 0) out = take_frame(source_->read(), now_ns);
  if (source_ && watchdog_.check(now_ns) == camera::FeedWatchdog::Change::Lost) {
    spdlog::warn("inputd: {}: no frame for {} ms from {}; keeping the last light", kDeviceName,
                 config_.loss_timeout_ms, source_->description());
    lost_since_ns_ = now_ns;
  }
  if (source_ && !watchdog_.live() && now_ns - lost_since_ns_ >= kReopenAfterLossNs) {
    spdlog::info("inputd: {}: reopening {} after {} s without frames", kDeviceName,
                 source_->description(), kReopenAfterLossNs / 1'000'000'000);
    source_.reset();
    lost_since_ns_ = now_ns;  // the next reopen, if this one delivers nothing either, in 5 s
    try_open(now_ns);
  }
  return out;
}

std::vector<mapping::TimedInput> CameraInput::take_frame(camera::FrameRead read,
                                                         std::int64_t now_ns) {
  using Status = camera::FrameRead::Status;
  switch (read.status) {
    case Status::NotReady:
      return {};
    case Status::Failed:
      bad_frame(read.error);
      return {};
    case Status::Ended:
      spdlog::warn("inputd: {}: {}; keeping the last light", kDeviceName, read.error);
      closed_reason_ = read.error;
      source_.reset();
      next_open_ns_ = now_ns + kReopenIntervalNs;
      return {};
    case Status::Frame:
      break;
  }
  if (const std::optional<std::string> problem = camera::frame_problem(read.frame.bgr)) {
    bad_frame(*problem);
    return {};
  }
  if (const std::optional<std::int64_t> bad = bad_frames_.good()) {
    spdlog::info("inputd: {}: good frames again after {} bad", kDeviceName, *bad);
  }
  if (watchdog_.good_frame(now_ns) == camera::FeedWatchdog::Change::Regained) {
    spdlog::info("inputd: {}: frames again from {}", kDeviceName, source_->description());
  }
  const camera::TrackerUpdate update = tracker_.process(read.frame.bgr, read.frame.t_ns);
  if (update.switched)
    spdlog::info("inputd: {}: flashlight {}", kDeviceName, update.on ? "seen" : "gone");
  if (!update.on || !update.smoothed) return {};
  return camera::light_inputs(geometry_.direction_of(*update.smoothed), read.frame.t_ns,
                              config_.azimuth_input, config_.elevation_input);
}

void CameraInput::bad_frame(const std::string& why) {
  if (bad_frames_.dropped()) spdlog::warn("inputd: {}: frame dropped: {}", kDeviceName, why);
}

std::optional<std::int64_t> CameraInput::next_deadline_ns() const {
  if (quiet_) return std::nullopt;
  if (!source_) return next_open_ns_;
  if (!watchdog_.live()) return lost_since_ns_ + kReopenAfterLossNs;
  return watchdog_.deadline_ns();
}

void CameraInput::set_quiet(bool quiet, std::int64_t now_ns) {
  if (quiet == quiet_) return;
  quiet_ = quiet;
  if (quiet) {
    if (source_)
      spdlog::info("inputd: {}: closing {} while the display is off", kDeviceName,
                   source_->description());
    source_.reset();
  } else {
    try_open(now_ns);
  }
}

std::vector<control::DevicePresence> CameraInput::devices() const {
  if (!source_) return {{kDeviceName, false, closed_reason_}};
  if (!watchdog_.live()) {
    return {{kDeviceName, false,
             fmt::format("no frame for {} ms from {}", config_.loss_timeout_ms,
                         source_->description())}};
  }
  return {{kDeviceName, true}};
}

}  // namespace hatchlight::inputd
