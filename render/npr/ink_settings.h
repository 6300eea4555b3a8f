#pragma once
// What the controls ask of the ink each frame, typed: the style, the outlines and the glow.
// The frame resolves it once a frame (frame/frame_settings.h); the passes get their parts.
#include <string>

namespace hatchlight::npr {

struct InkSettings {
  std::string style_name;  // a Style::name; one the renderer was not given keeps the last
  bool outline_enabled = false;
  float outline_width_px = 0.0f;  // before the style's outline_width_scale
  bool glow_enabled = false;
};

}  // namespace hatchlight::npr
