#pragma once
// The camera-sized buffers of one frame: the G-buffer (depth texture + one RGBA32UI texel
// of normal, hatch coordinates, mip level and flags per pixel, layout in
// shaders/gbuffer_layout.glsl), the visibility a technique writes, and the inked output.
// Full-screen passes read the G-buffer, so a moving light costs no camera geometry.
// The visibility and output framebuffers share a copy of the G-buffer's stencil (bits in
// frame_view.h), so their passes stencil-test to the pixels they concern and llvmpipe skips
// whole blocks of background; it is a copy because the G-buffer's own depth-stencil texture
// is sampled by those passes (attaching it would be a feedback loop).
#include <optional>

#include "gl/colour_target.h"
#include "gl/objects.h"

namespace hatchlight::frame {

class RenderTargets {
 public:
  RenderTargets(int width_px, int height_px);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  GLuint depth_texture() const { return depth_stencil_.get(); }
  GLuint gbuffer_texture() const { return gbuffer_.get(); }
  GLuint gbuffer_framebuffer() const { return gbuffer_fbo_.get(); }
  GLuint visibility_framebuffer() const { return visibility_fbo_.get(); }
  GLuint visibility_texture() const { return visibility_.get(); }
  GLuint output_framebuffer() const { return output_fbo_.get(); }
  GLuint output_texture() const { return output_.get(); }
  // Copies the G-buffer's stencil into the visibility/output passes' stencil (once per
  // G-buffer pass).
  void copy_gbuffer_stencil() const;
  // R32UI, for the tone the ink is asked for (`render --aux tone`); made on first use, so a
  // kiosk that never asks holds none.
  GLuint tone_target_framebuffer();

 private:
  int width_px_;
  int height_px_;
  gl::Texture depth_stencil_;
  gl::Texture gbuffer_;
  gl::Texture visibility_;
  gl::Texture output_;
  gl::Renderbuffer pass_stencil_;
  gl::Framebuffer gbuffer_fbo_;
  gl::Framebuffer visibility_fbo_;
  gl::Framebuffer output_fbo_;
  std::optional<gl::ColourTarget> tone_target_;  // made on the first request
};

}  // namespace hatchlight::frame
