#include "npr/hatching_pass.h"

#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>

#include "frame/frame_view.h"

namespace hatchlight::npr {
namespace {

glm::mat2 rotation(float degrees) {
  float r = glm::radians(degrees);
  return glm::mat2(std::cos(r), std::sin(r), -std::sin(r), std::cos(r));
}

}  // namespace

HatchingPass::HatchingPass(const TonalArtMap& map)
    : tam_(map), program_(gl::Program::from_files("scene.vert", "hatching.frag")) {}

void HatchingPass::draw(const frame::GpuScene& scene, const HatchingInputs& inputs,
                        const Style& style) {
  glBindFramebuffer(GL_FRAMEBUFFER, inputs.target_framebuffer);
  glViewport(0, 0, inputs.width_px, inputs.height_px);
  glm::vec3 paper = srgb_to_linear(style.paper_srgb);
  glClearColor(style.paper_srgb.r, style.paper_srgb.g, style.paper_srgb.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);

  const gl::Program& p = program_;
  p.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, inputs.visibility_texture);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, tam_.dark());
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, tam_.light());
  p.set("u_visibility", 0);
  p.set("u_tam_dark", 1);
  p.set("u_tam_light", 2);
  p.set("u_view_projection", inputs.view_projection);
  p.set("u_light_position_m", inputs.light.position_m);
  p.set("u_light_direction", inputs.light.direction);
  p.set("u_directional", int(inputs.light.type == scene::LightType::Directional));
  p.set("u_ambient_tone", style.ambient_tone);
  p.set("u_darkest_ink", tam_.darkest_ink());
  p.set("u_light_hatch_rotation", rotation(style.light_hatch_angle_deg));
  p.set("u_shadow_hatch_rotation", rotation(style.shadow_hatch_angle_deg));
  p.set("u_shadow_ink_near", style.shadow_ink_near);
  p.set("u_shadow_ink_far", style.shadow_ink_far);
  p.set("u_occluder_range_m", frame::kOccluderRangeM);
  p.set("u_occluder_falloff_m", style.occluder_falloff_m);
  p.set("u_ink_linear", srgb_to_linear(style.ink_srgb));
  p.set("u_paper_linear", paper);
  scene.draw(frame::DrawSet::All, [&](const frame::DrawnObject& object) {
    p.set("u_model", object.model);
    p.set("u_normal_matrix", glm::mat3(glm::inverseTranspose(object.model)));
  });
  glDepthMask(GL_TRUE);
}

}  // namespace hatchlight::npr
