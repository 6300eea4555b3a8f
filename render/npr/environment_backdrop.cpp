#include "npr/environment_backdrop.h"

#include "view/frame_view.h"

namespace hatchlight::npr {

EnvironmentBackdrop::EnvironmentBackdrop(const scene::Environment& environment)
    : program_(gl::Program::from_files("fullscreen.vert", "environment_backdrop.frag")),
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

void EnvironmentBackdrop::draw(const glm::mat4& window_to_world, GLuint tam_array, GLuint ink_ramp,
                               int tam_size_texels, float ambient_tone) const {
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0u);
  glStencilFunc(GL_NOTEQUAL, GLint(view::kStencilPresent), view::kStencilPresent);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  program_.use();
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D_ARRAY, tam_array);
  glActiveTexture(GL_TEXTURE5);
  glBindTexture(GL_TEXTURE_2D, ink_ramp);
  glActiveTexture(GL_TEXTURE7);
  glBindTexture(GL_TEXTURE_2D, tone_.get());
  program_.set("u_tam", 1);
  program_.set("u_ink_ramp", 5);
  program_.set("u_backdrop_tone", 7);
  program_.set("u_window_to_world", window_to_world);
  program_.set("u_inverse_tam_texels", 1.0f / float(tam_size_texels));
  program_.set("u_ambient_tone", ambient_tone);
  fullscreen_.draw();
  glDisable(GL_STENCIL_TEST);
}

}  // namespace hatchlight::npr
