#pragma once
// Inks the visible surfaces, full screen over the G-buffer: tone from N·L through the tonal art map, crossing
// hatch where the visibility texture says shadow. Reads the visibility texture only —
// never a shadow technique.
#include "frame/gbuffer_inputs.h"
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
  GLuint target_framebuffer = 0;
};

class HatchingPass {
 public:
  explicit HatchingPass(const TonalArtMap& map);
  void draw(const HatchingInputs& inputs, const Style& style);

 private:
  TamTextures tam_;
  gl::Texture ink_ramp_;
  Style ramp_style_;  // the style ink_ramp_ was made for
  gl::Program program_;
  gl::FullscreenTriangle fullscreen_;
};

}  // namespace hatchlight::npr
