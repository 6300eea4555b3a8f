#pragma once
// Glow of selected objects (scene `glow = true`, the glow.enabled control): their mask from
// the G-buffer's object ids, a separable Gaussian blur at half resolution, laid over the
// picture as a tint towards the style's glow colour. Trade-offs: the mask and blur (about
// 2 x 25 taps at a quarter of the pixels) are kept until the G-buffer changes, so a moving
// light pays one filtered tap a pixel, and only inside the glowing objects' screen bounds
// grown by the blur's reach (the mask is exactly zero beyond, where the tint would leave the
// picture as it is); half resolution is invisible in a halo this soft.
#include <vector>

#include <glm/glm.hpp>

#include "view/gbuffer_inputs.h"
#include "view/screen_bounds.h"
#include "gl/colour_target.h"
#include "gl/fullscreen_triangle.h"
#include "gl/program.h"

namespace hatchlight::npr {

inline constexpr float kGlowSigmaPx = 8.0f;   // at full resolution
inline constexpr float kGlowStrength = 0.8f;  // tint at the middle of a glowing object

class GlowPass {
 public:
  // `glowing_ids`: the G-buffer object ids (scene index + 1, at most 255) that glow.
  GlowPass(int width_px, int height_px, std::vector<int> glowing_ids);
  bool has_glowing_objects() const { return !glowing_ids_.empty(); }
  // The G-buffer changed: the next draw makes the mask and blur again.
  void invalidate() { blurred_ = false; }
  // `glowing_rect`: the pixels the glowing objects can cover (their boxes on screen); the
  // tint is laid over them and as far round as the blur reaches.
  void draw(const view::GBufferInputs& gbuffer, GLuint target_framebuffer,
            const glm::vec3& glow_srgb, const view::ScreenRect& glowing_rect);

 private:
  void blur_pass(const gl::ColourTarget& source, const gl::ColourTarget& target, glm::ivec2 step);

  std::vector<int> glowing_ids_;
  int glow_width_px_;
  int glow_height_px_;
  gl::ColourTarget mask_;    // the mask, then the blur's second pass
  gl::ColourTarget across_;  // the blur's first pass
  std::vector<float> kernel_;
  bool blurred_ = false;
  gl::Program mask_program_;
  gl::Program blur_program_;
  gl::Program composite_program_;
  gl::FullscreenTriangle fullscreen_;
};

}  // namespace hatchlight::npr
