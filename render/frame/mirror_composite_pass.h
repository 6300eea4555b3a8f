#pragma once
// Lays a mirror plane's reflection (frame/reflection_view.h) into the main output, on that
// mirror face's pixels only (shaders/mirror_composite.frag: the rule of ink over ink), or writes
// the visibility seen in it for `render --aux reflection`.
#include <glm/glm.hpp>

#include "gl/fullscreen_triangle.h"
#include "gl/program.h"
#include "view/gbuffer_inputs.h"
#include "view/screen_bounds.h"

namespace hatchlight::frame {

struct MirrorCompositeInputs {
  view::GBufferInputs camera_gbuffer;
  GLuint reflected_gbuffer_texture = 0;
  GLuint reflected_texture = 0;  // its ink (RGBA8 sRGB) or its visibility (R: 1 lit ... 0)
  int mirror_object_id = 0;      // the scene index + 1, as the G-buffer stores it
  glm::vec3 mirror_normal{0.0f, 1.0f, 0.0f};
  float reflect = 1.0f;
  glm::vec3 paper_srgb{1.0f};
  view::ScreenRect mirror_rect;  // no face pixel outside it
  GLuint target_framebuffer = 0;
};

enum class MirrorCompositeOutput { Ink, VisibilityBits };

class MirrorCompositePass {
 public:
  MirrorCompositePass();
  void draw(const MirrorCompositeInputs& inputs, MirrorCompositeOutput output);

 private:
  gl::Program ink_program_;
  gl::Program visibility_program_;
  gl::FullscreenTriangle fullscreen_;
};

}  // namespace hatchlight::frame
