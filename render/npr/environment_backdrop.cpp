#include "npr/environment_backdrop.h"

#include "view/frame_view.h"

namespace hatchlight::npr {

bool BackdropInputs::same_picture(const BackdropInputs& other) const {
  return width_px == other.width_px && height_px == other.height_px &&
         window_to_world == other.window_to_world && tam_array == other.tam_array &&
         tam_size_texels == other.tam_size_texels && ambient_tone == other.ambient_tone;
}

EnvironmentBackdrop::EnvironmentBackdrop(const scene::Environment& environment)
    : ink_program_(gl::Program::from_files("fullscreen.vert", "environment_backdrop.frag",
                                           "#define CACHED_COPY 0\n")),
      copy_program_(gl::Program::from_files("fullscreen.vert", "environment_backdrop.frag",
                                            "#define CACHED_COPY 1\n")),
      tone_(gl::Texture::create()) {
  glBindTexture(GL_TEXTURE_2D, tone_.get());
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_R8, environment.backdrop_width_texels,
                 environment.backdrop_height_texels);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, environment.backdrop_width_texels,
                  environment.backdrop_height_texels, GL_RED, GL_UNSIGNED_BYTE,
                  environment.backdrop_tone.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  // Round in azimuth, clamped at the poles.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void EnvironmentBackdrop::draw(const BackdropInputs& inputs, GLuint ink_ramp) {
  glDisable(GL_SCISSOR_TEST);
  if (!inked_ || !inputs.same_picture(inked_for_)) {
    if (!inked_target_.framebuffer || inputs.width_px != inked_for_.width_px ||
        inputs.height_px != inked_for_.height_px) {
      inked_target_ = gl::ColourTarget::create(GL_RGBA8, inputs.width_px, inputs.height_px,
                                               GL_NEAREST, "environment backdrop");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, inked_target_.framebuffer.get());
    glViewport(0, 0, inputs.width_px, inputs.height_px);
    ink_program_.use();
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D_ARRAY, inputs.tam_array);
    glActiveTexture(GL_TEXTURE5);
    glBindTexture(GL_TEXTURE_2D, ink_ramp);
    glActiveTexture(GL_TEXTURE7);
    glBindTexture(GL_TEXTURE_2D, tone_.get());
    ink_program_.set("u_tam", 1);
    ink_program_.set("u_ink_ramp", 5);
    ink_program_.set("u_backdrop_tone", 7);
    ink_program_.set("u_window_to_world", inputs.window_to_world);
    ink_program_.set("u_inverse_tam_texels", 1.0f / float(inputs.tam_size_texels));
    ink_program_.set("u_ambient_tone", inputs.ambient_tone);
    fullscreen_.draw();
    inked_for_ = inputs;
    inked_ = true;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, inputs.target_framebuffer);
  glViewport(0, 0, inputs.width_px, inputs.height_px);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0u);
  glStencilFunc(GL_NOTEQUAL, GLint(view::kStencilPresent), view::kStencilPresent);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  copy_program_.use();
  glActiveTexture(GL_TEXTURE7);
  glBindTexture(GL_TEXTURE_2D, inked_target_.texture.get());
  copy_program_.set("u_inked_backdrop", 7);
  fullscreen_.draw();
  glDisable(GL_STENCIL_TEST);
}

}  // namespace hatchlight::npr
