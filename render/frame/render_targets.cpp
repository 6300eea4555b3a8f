#include "frame/render_targets.h"

#include "gl/texture_parameters.h"

#include <stdexcept>
#include <string>

#include <spdlog/fmt/fmt.h>

namespace hatchlight::frame {
namespace {

// The passes' stencil: only its stencil is used (they test no depth).
gl::Renderbuffer stencil_renderbuffer(GLenum format, int width, int height) {
  gl::Renderbuffer renderbuffer = gl::Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer.get());
  glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return renderbuffer;
}

// Errors an earlier command left, read off so a check after the next command sees its own; a
// bounded number (a lost context may keep reporting one).
constexpr int kMaxPendingErrors = 16;

void clear_pending_gl_errors() {
  for (int i = 0; i < kMaxPendingErrors && glGetError() != GL_NO_ERROR; ++i) {
  }
}

// depth_stencil = 0: colour only; a packed depth-stencil texture, or a renderbuffer attached
// as stencil when `renderbuffer`. An incomplete one throws, or is returned empty when not
// `required`.
gl::Framebuffer framebuffer(GLuint colour, GLuint depth_stencil, const char* what,
                            bool renderbuffer = false, bool required = true) {
  gl::Framebuffer fbo = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
  if (depth_stencil != 0 && renderbuffer) {
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              depth_stencil);
  } else if (depth_stencil != 0) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D,
                           depth_stencil, 0);
  }
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status == GL_FRAMEBUFFER_COMPLETE) return fbo;
  if (!required) return {};
  throw std::runtime_error(fmt::format("{} framebuffer incomplete: {:#x}", what, status));
}

}  // namespace

RenderTargets::RenderTargets(int width_px, int height_px)
    : width_px_(width_px),
      height_px_(height_px),
      depth_stencil_(gl::clamped_texture(GL_DEPTH24_STENCIL8, width_px, height_px, GL_NEAREST)),
      gbuffer_(gl::clamped_texture(GL_RGBA32UI, width_px, height_px, GL_NEAREST)),
      visibility_(gl::clamped_texture(GL_RGBA8, width_px, height_px, GL_NEAREST)),
      output_(gl::clamped_texture(GL_RGBA8, width_px, height_px, GL_NEAREST)),
      pass_stencil_(stencil_renderbuffer(GL_STENCIL_INDEX8, width_px, height_px)) {
  gbuffer_fbo_ = framebuffer(gbuffer_.get(), depth_stencil_.get(), "G-buffer");
  // A byte a pixel, not four (2.8 MB less at 1280x720), where the driver takes a stencil-only
  // attachment beside the colour and blits the G-buffer's packed stencil into it: Mesa does
  // (the stencil bits match); GLES 3.0 may answer FRAMEBUFFER_UNSUPPORTED and asks a blit for
  // equal formats, so a driver that refuses either gets the packed format.
  visibility_fbo_ = framebuffer(visibility_.get(), pass_stencil_.get(), "visibility", true, false);
  output_fbo_ = framebuffer(output_.get(), pass_stencil_.get(), "output", true, false);
  bool stencil_only = visibility_fbo_ && output_fbo_;
  if (stencil_only) {
    clear_pending_gl_errors();
    copy_gbuffer_stencil();
    stencil_only = glGetError() == GL_NO_ERROR;
  }
  if (!stencil_only) {
    pass_stencil_ = stencil_renderbuffer(GL_DEPTH24_STENCIL8, width_px, height_px);
    visibility_fbo_ = framebuffer(visibility_.get(), pass_stencil_.get(), "visibility", true);
    output_fbo_ = framebuffer(output_.get(), pass_stencil_.get(), "output", true);
  }
}

void RenderTargets::copy_gbuffer_stencil() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gbuffer_fbo_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, visibility_fbo_.get());
  glBlitFramebuffer(0, 0, width_px_, height_px_, 0, 0, width_px_, height_px_, GL_STENCIL_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
}

GLuint RenderTargets::tone_target_framebuffer() {
  if (!tone_target_) {
    tone_target_ =
        gl::ColourTarget::create(GL_R32UI, width_px_, height_px_, GL_NEAREST, "tone target");
  }
  return tone_target_->framebuffer.get();
}

}  // namespace hatchlight::frame
