#include "frame/gbuffer_pass.h"

#include <glm/gtc/matrix_inverse.hpp>

namespace hatchlight::frame {

GBufferPass::GBufferPass() : program_(gl::Program::from_files("scene.vert", "gbuffer.frag")) {}

void GBufferPass::draw(const GpuScene& scene, GLuint framebuffer, int width_px, int height_px,
                       const glm::mat4& view_projection) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width_px, height_px);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClearColor(0.5f, 0.5f, 0.5f, 0.0f);
  glClearDepthf(1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  program_.use();
  program_.set("u_view_projection", view_projection);
  scene.draw(DrawSet::All, [&](const DrawnObject& object) {
    program_.set("u_model", object.model);
    program_.set("u_normal_matrix", glm::mat3(glm::inverseTranspose(object.model)));
    program_.set("u_object_id", float(object.index + 1) / 255.0f);
  });
}

}  // namespace hatchlight::frame
