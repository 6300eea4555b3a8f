#pragma once
// The environment probe as the backdrop (a scene's [environment] with irradiance_only =
// false): on the pixels where no surface is, its tone in the view direction, hatched in screen
// space (shaders/environment_backdrop.frag). Made only for such scenes. The backdrop depends
// on the camera, the size and the style only, so it is inked once into a texture of its own
// and each frame lays it with one fetch a pixel.
#include "gl/colour_target.h"
#include "gl/fullscreen_triangle.h"
#include "gl/program.h"
#include "scene/environment.h"

namespace hatchlight::npr {

struct BackdropInputs {
  GLuint target_framebuffer = 0;  // with the G-buffer's stencil
  int width_px = 0;
  int height_px = 0;
  glm::mat4 window_to_world{1.0f};
  GLuint tam_array = 0;  // the style's tonal art map, as the hatching uses it
  int tam_size_texels = 0;
  float ambient_tone = 0.0f;

  bool same_picture(const BackdropInputs& other) const;  // all but the target
};

class EnvironmentBackdrop {
 public:
  explicit EnvironmentBackdrop(const scene::Environment& environment);

  // Lays the backdrop where the target's stencil says no surface; stencil and scissor set here
  // and left off. Re-inks it first when the inputs changed or invalidate() was called.
  void draw(const BackdropInputs& inputs, GLuint ink_ramp);
  // The ink ramp was remade (its texture name may be reused).
  void invalidate() { inked_ = false; }

 private:
  gl::Program ink_program_;   // probe tone → ink, every pixel
  gl::Program copy_program_;  // the inked backdrop → the target, under the stencil
  gl::Texture tone_;
  gl::ColourTarget inked_target_;
  BackdropInputs inked_for_;
  bool inked_ = false;
  gl::FullscreenTriangle fullscreen_;
};

}  // namespace hatchlight::npr
