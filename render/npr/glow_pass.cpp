#include "npr/glow_pass.h"

#include <algorithm>
#include <stdexcept>

#include "npr/gaussian_kernel.h"

namespace hatchlight::npr {
namespace {

constexpr int kMaxBlurRadiusPx = 32;  // shaders/gaussian_blur.frag's weight array

}  // namespace

GlowPass::GlowPass(int width_px, int height_px, std::vector<int> glowing_ids)
    : glowing_ids_(std::move(glowing_ids)),
      glow_width_px_(std::max(width_px / 2, 1)),
      glow_height_px_(std::max(height_px / 2, 1)),
      kernel_(gaussian_half_kernel(0.5f * kGlowSigmaPx)) {
  if (kernel_.size() > std::size_t(kMaxBlurRadiusPx) + 1)
    throw std::invalid_argument("glow blur too wide");
  for (int id : glowing_ids_) {
    if (id < 1 || id > 255)
      throw std::invalid_argument("glow: object id outside the G-buffer's 8 bits");
  }
  if (!has_glowing_objects()) return;  // nothing is made for an effect the scene does not use
  mask_ = gl::ColourTarget::create(GL_R8, glow_width_px_, glow_height_px_, GL_LINEAR, "glow mask");
  across_ =
      gl::ColourTarget::create(GL_R8, glow_width_px_, glow_height_px_, GL_LINEAR, "glow blur");
  mask_program_ = gl::Program::from_files("fullscreen.vert", "glow_mask.frag");
  blur_program_ = gl::Program::from_files("fullscreen.vert", "gaussian_blur.frag");
  composite_program_ = gl::Program::from_files("fullscreen.vert", "glow_composite.frag");
}

void GlowPass::blur_pass(const gl::ColourTarget& source, const gl::ColourTarget& target,
                         glm::ivec2 step) {
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.get());
  blur_program_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, source.texture.get());
  blur_program_.set("u_source", 0);
  blur_program_.set("u_step", step);
  blur_program_.set("u_radius", int(kernel_.size()) - 1);
  blur_program_.set_array("u_weights", kernel_.data(), int(kernel_.size()));
  fullscreen_.draw();
}

void GlowPass::draw(const view::GBufferInputs& gbuffer, GLuint target_framebuffer,
                    const glm::vec3& glow_srgb, const view::ScreenRect& glowing_rect) {
  if (!has_glowing_objects()) return;
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  if (!blurred_) {
    glViewport(0, 0, glow_width_px_, glow_height_px_);
    glBindFramebuffer(GL_FRAMEBUFFER, mask_.framebuffer.get());
    mask_program_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, gbuffer.gbuffer_texture);
    mask_program_.set("u_gbuffer", 0);
    GLuint words[8] = {};
    for (int id : glowing_ids_) words[id / 32] |= 1u << (id % 32);
    mask_program_.set_array("u_glowing", words, 8);
    mask_program_.set("u_gbuffer_per_glow_px",
                      glm::vec2(float(gbuffer.width_px) / float(glow_width_px_),
                                float(gbuffer.height_px) / float(glow_height_px_)));
    fullscreen_.draw();
    blur_pass(mask_, across_, {1, 0});
    blur_pass(across_, mask_, {0, 1});
    blurred_ = true;
  }
  // The blurred mask is nonzero within the kernel's radius (glow texels) of a glowing pixel's
  // texel, and the composite's bilinear tap reaches one texel further: in picture pixels,
  // twice that (and a pixel for the rounding of an odd size), beyond which the tint's alpha is
  // exactly zero.
  const int reach_px = 2 * (int(kernel_.size()) + 1) + 2;
  const view::ScreenRect tinted =
      view::intersect({glowing_rect.x0 - reach_px, glowing_rect.y0 - reach_px,
                       glowing_rect.x1 + reach_px, glowing_rect.y1 + reach_px},
                      view::full_screen(gbuffer.width_px, gbuffer.height_px));
  if (tinted.empty()) return;
  glViewport(0, 0, gbuffer.width_px, gbuffer.height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, target_framebuffer);
  glEnable(GL_SCISSOR_TEST);
  glScissor(tinted.x0, tinted.y0, tinted.width(), tinted.height());
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  composite_program_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, mask_.texture.get());
  composite_program_.set("u_glow", 0);
  composite_program_.set("u_glow_srgb", glow_srgb);
  composite_program_.set("u_strength", kGlowStrength);
  composite_program_.set("u_inverse_output_px", glm::vec2(1.0f / float(gbuffer.width_px),
                                                          1.0f / float(gbuffer.height_px)));
  fullscreen_.draw();
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace hatchlight::npr
