#pragma once
// The camera-sized buffers of one frame. One depth-stencil renderbuffer is shared by the
// G-buffer (which writes it) and the visibility and ink passes (which only test against
// it), so the later passes shade exactly the visible surface and nothing behind it.
#include "gl/objects.h"

namespace hatchlight::frame {

class RenderTargets {
 public:
  RenderTargets(int width_px, int height_px);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  GLuint gbuffer_framebuffer() const { return gbuffer_fbo_.get(); }
  GLuint normal_texture() const { return normal_.get(); }
  GLuint visibility_framebuffer() const { return visibility_fbo_.get(); }
  GLuint visibility_texture() const { return visibility_.get(); }
  GLuint output_framebuffer() const { return output_fbo_.get(); }

 private:
  int width_px_;
  int height_px_;
  gl::Renderbuffer depth_stencil_;
  gl::Texture normal_;
  gl::Texture visibility_;
  gl::Texture output_;
  gl::Framebuffer gbuffer_fbo_;
  gl::Framebuffer visibility_fbo_;
  gl::Framebuffer output_fbo_;
};

}  // namespace hatchlight::frame
