#pragma once
// Where camera frames come from, as the daemon's poll() loop sees it: one fd that becomes
// readable when a frame (or an error) is waiting, and a non-blocking read. The libcamera
// backend signals through an eventfd written by its completion handler; the synthetic and
// file sources through a timerfd at their frame rate. So every source fits the same loop and
// none blocks it.
#include <string>

#include "camera/camera_frame.h"

namespace hatchlight::camera {

struct FrameRead {
  enum class Status {
    Frame,     // `frame` holds a picture (still to be checked with frame_problem)
    NotReady,  // nothing waiting (a spurious wake-up, or a source pausing)
    Failed,    // `error` says what went wrong; the source may deliver again later
    Ended,     // a file source reached its end and does not loop
  };
  Status status = Status::NotReady;
  CameraFrame frame = {};
  std::string error = {};
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Readable (POLLIN) when read() has something; always valid while the source lives.
  virtual int fd() const = 0;
  // Never blocks. Call after fd() polled readable (calling it otherwise returns NotReady).
  virtual FrameRead read() = 0;
  // "synthetic", "file /path/x.mp4", "libcamera /base/soc/...", for logs.
  virtual const std::string& description() const = 0;
};

}  // namespace hatchlight::camera
