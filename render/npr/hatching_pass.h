#pragma once
// Inks the visible surfaces over the G-buffer (stencil: surface pixels only): tone from N·L through the tonal art map, crossing
// hatch where the visibility texture says shadow. Reads the visibility texture only —
// never a shadow technique.
#include <array>
#include <cstdint>

#include "frame/gbuffer_inputs.h"
#include "frame/screen_bounds.h"
#include "gl/fullscreen_triangle.h"
#include "gl/program.h"
#include "npr/style.h"
#include "npr/tam_textures.h"
#include "scene/scene.h"

namespace hatchlight::npr {

struct HatchingInputs {
  frame::GBufferInputs gbuffer;
  scene::LightPose light;
  GLuint visibility_texture = 0;
  GLuint target_framebuffer = 0;  // with the G-buffer's stencil (frame/frame_view.h bits)
  frame::ScreenRect surface_rect;  // the surfaces' screen bounds; outside is paper
};

class HatchingPass {
 public:
  explicit HatchingPass(const TonalArtMap& map);
  void draw(const HatchingInputs& inputs, const Style& style);

 private:
  TamTextures tam_;
  gl::Texture ink_ramp_;
  Style ramp_style_;  // the style ink_ramp_ was made for
  std::array<uint8_t, 4> paper_rgba_{};
  gl::Program programs_[2];  // point, directional light
  gl::FullscreenTriangle fullscreen_;
};

}  // namespace hatchlight::npr
