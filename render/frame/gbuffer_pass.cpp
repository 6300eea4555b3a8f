#include "frame/gbuffer_pass.h"

#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>

#include "view/frame_view.h"

namespace hatchlight::frame {
namespace {

glm::mat2 rotation(float degrees) {
  float r = glm::radians(degrees);
  return glm::mat2(std::cos(r), std::sin(r), -std::sin(r), std::cos(r));
}

}  // namespace

GBufferPass::GBufferPass() : program_(gl::Program::from_files("scene.vert", "gbuffer.frag")) {}

void GBufferPass::draw(const view::GpuScene& scene, GLuint framebuffer, int width_px, int height_px,
                       const GBufferSettings& settings) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width_px, height_px);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  // Stencil: the kStencil* bits of the surface that wins the depth test.
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFFu);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  const GLuint background[4] = {0, 0, 0, 0};  // "present" bit clear
  glClearBufferuiv(GL_COLOR, 0, background);
  glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
  const gl::Program& p = program_;
  p.use();
  p.set("u_view_projection", settings.view_projection);
  p.set("u_light_hatch_rotation", rotation(settings.light_hatch_angle_deg));
  p.set("u_shadow_hatch_rotation", rotation(settings.shadow_hatch_angle_deg));
  p.set("u_hatch_density", settings.hatch_density);
  p.set("u_tam_size_texels", float(settings.tam_size_texels));
  p.set("u_tam_max_lod", float(settings.tam_level_count - 1));
  p.set("u_clip_plane", settings.clip_plane);
  p.set("u_mask_object_id", settings.mask_object_id);
  if (settings.mask_object_id != 0) {
    glActiveTexture(GL_TEXTURE1);  // unit 0: the sprites' (view::set_sprite_uniforms)
    glBindTexture(GL_TEXTURE_2D, settings.mask_gbuffer);
    p.set("u_mask_gbuffer", 1);
    glActiveTexture(GL_TEXTURE0);
  }
  scene.draw(view::DrawSet::All, [&](const view::DrawnObject& object) {
    p.set("u_model", object.model);
    p.set("u_normal_matrix", glm::mat3(glm::inverseTranspose(object.model)));
    p.set("u_object_id", GLuint(object.index + 1));
    p.set("u_receives_shadow", int(object.receives_shadow));
    view::set_sprite_uniforms(p, object);
    glStencilFunc(
        GL_ALWAYS,
        GLint(view::kStencilPresent | (object.receives_shadow ? view::kStencilReceiver : 0u)),
        0xFFu);
  });
  glDisable(GL_STENCIL_TEST);
}

}  // namespace hatchlight::frame
