#pragma once
// Binds what shaders/gbuffer_read.glsl declares, for any full-screen pass.
#include <glm/glm.hpp>

#include "gl/program.h"

namespace hatchlight::view {

struct GBufferInputs {
  GLuint depth_texture = 0;
  GLuint gbuffer_texture = 0;
  glm::mat4 inverse_view_projection{1.0f};
  int width_px = 0;
  int height_px = 0;
};

// Uses texture units first_unit and first_unit + 1.
inline void bind_gbuffer_inputs(const gl::Program& program, const GBufferInputs& inputs,
                                int first_unit) {
  glActiveTexture(GLenum(GL_TEXTURE0 + first_unit));
  glBindTexture(GL_TEXTURE_2D, inputs.depth_texture);
  glActiveTexture(GLenum(GL_TEXTURE0 + first_unit + 1));
  glBindTexture(GL_TEXTURE_2D, inputs.gbuffer_texture);
  program.set("u_camera_depth", first_unit);
  program.set("u_gbuffer", first_unit + 1);
  program.set("u_inverse_view_projection", inputs.inverse_view_projection);
  program.set("u_viewport_px", glm::vec2(float(inputs.width_px), float(inputs.height_px)));
}

}  // namespace hatchlight::view
