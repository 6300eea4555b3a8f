#pragma once
// The environment probe as the backdrop (a scene's [environment] with irradiance_only =
// false): on the pixels where no surface is, its tone in the view direction, hatched in screen
// space (shaders/environment_backdrop.frag). Made only for such scenes.
#include "gl/fullscreen_triangle.h"
#include "gl/program.h"
#include "scene/environment.h"

namespace hatchlight::npr {

class EnvironmentBackdrop {
 public:
  explicit EnvironmentBackdrop(const scene::Environment& environment);

  // Into the bound framebuffer (its stencil: the G-buffer's), stencil and scissor set here and
  // left off. `tam_array` and `ink_ramp` as the hatching uses them.
  void draw(const glm::mat4& window_to_world, GLuint tam_array, GLuint ink_ramp,
            int tam_size_texels, float ambient_tone) const;

 private:
  gl::Program program_;
  gl::Texture tone_;
  gl::FullscreenTriangle fullscreen_;
};

}  // namespace hatchlight::npr
