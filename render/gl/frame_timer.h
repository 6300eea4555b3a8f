#pragma once
// Times a stretch of GL work: with GL_EXT_disjoint_timer_query where the driver has it (the
// GPU's own clock, no stall in the measured work; Mesa's llvmpipe has it too, its figures a few
// per cent below wall time), else wall time around glFinish.
#include "gl/gl.h"

namespace hatchlight::gl {

class FrameTimer {
 public:
  FrameTimer();  // needs a current context
  ~FrameTimer();
  FrameTimer(const FrameTimer&) = delete;
  FrameTimer& operator=(const FrameTimer&) = delete;

  bool uses_gpu_queries() const { return query_ != 0; }
  void begin();
  struct Lap {
    double ms = 0.0;       // the GPU's time where queries work, else wall_ms
    double wall_ms = 0.0;  // begin() to the end of glFinish(), always
  };
  // Waits for the work since begin(). A timer query the GPU reports as disjoint (clock
  // changed mid-way) falls back to that frame's wall time.
  Lap end();

 private:
  GLuint query_ = 0;
  uint64_t start_ns_ = 0;
};

}  // namespace hatchlight::gl
