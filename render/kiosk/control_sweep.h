#pragma once
// `hatchlight render --sweep KEY=FROM:TO`: one float control moved linearly over the frames.
// Checked whole before anything is rendered or written: FROM and TO are whole numbers (no
// trailing text) and, for a key that does not wrap, both within its range, so every frame's
// value is (each lies between them). A wrapping key (light.azimuth) takes any finite ends and
// wraps each frame's value into its range.
#include <string>

namespace hatchlight::app {

struct ControlSweep {
  std::string key;
  double from = 0.0;
  double to = 0.0;
};

// Throws std::runtime_error("--sweep TEXT: ...") naming the part that is wrong.
ControlSweep parse_control_sweep(const std::string& text);

// Frame `frame` of `frames`' assignment, "light.elevation=45".
std::string swept_assignment(const ControlSweep& sweep, int frame, int frames);

}  // namespace hatchlight::app
