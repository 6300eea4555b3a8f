#include "gl/pipeline_state.h"

#include <initializer_list>

#include "gl/gl.h"

namespace hatchlight::gl {

void reset_pipeline_state() {
  for (GLenum capability : {GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE,
                            GL_POLYGON_OFFSET_FILL}) {
    glDisable(capability);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glStencilMask(~0u);
  glDepthFunc(GL_LESS);
  GLint texture_units = 0;
  glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &texture_units);
  for (GLint unit = 0; unit < texture_units; ++unit) glBindSampler(GLuint(unit), 0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace hatchlight::gl
