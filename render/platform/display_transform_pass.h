#pragma once
// The last pass when the turn is not the plane's: the picture drawn onto the scan-out rotated
// and mirrored, one texel per pixel (display_transform.frag). Made only for a transform that
// is not the identity: rotation 0 without a mirror costs no pass.
#include "gl/fullscreen_triangle.h"
#include "gl/program.h"
#include "platform/display_transform.h"

namespace hatchlight::platform {

class DisplayTransformPass {
 public:
  DisplayTransformPass(const DisplayTransform& transform, PixelSize output);
  // Draws the picture texture (output's size turned) into `target_framebuffer`.
  void draw(GLuint picture_texture, GLuint target_framebuffer) const;

 private:
  gl::Program program_;
  gl::FullscreenTriangle fullscreen_;
  PixelTurn turn_;
  PixelSize output_;
  PixelSize picture_;
};

}  // namespace hatchlight::platform
