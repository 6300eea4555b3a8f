#pragma once
// A timerfd ticking at a frame rate: what makes a generated or file source readable in
// poll() the way a camera is when a frame completes.
#include <cstdint>

#include "control/util/unique_fd.h"

namespace hatchlight::camera {

class FramePacer {
 public:
  explicit FramePacer(double frames_per_s);  // throws std::runtime_error
  int fd() const { return fd_.get(); }
  // Ticks since the last call (0 when none is due); never blocks.
  std::uint64_t take_ticks();

 private:
  control::UniqueFd fd_;
};

}  // namespace hatchlight::camera
