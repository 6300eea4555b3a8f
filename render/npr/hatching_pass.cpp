#include "npr/hatching_pass.h"

#include "frame/frame_view.h"

namespace hatchlight::npr {
HatchingPass::HatchingPass(const TonalArtMap& map)
    : tam_(map), program_(gl::Program::from_files("fullscreen.vert", "hatching.frag")) {}

void HatchingPass::draw(const HatchingInputs& inputs, const Style& style) {
  glBindFramebuffer(GL_FRAMEBUFFER, inputs.target_framebuffer);
  glViewport(0, 0, inputs.gbuffer.width_px, inputs.gbuffer.height_px);
  glDisable(GL_DEPTH_TEST);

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
  frame::bind_gbuffer_inputs(p, inputs.gbuffer, 3);
  p.set("u_light_position_m", inputs.light.position_m);
  p.set("u_light_direction", inputs.light.direction);
  p.set("u_directional", int(inputs.light.type == scene::LightType::Directional));
  p.set("u_ambient_tone", style.ambient_tone);
  p.set("u_darkest_ink", tam_.darkest_ink());
  p.set("u_shadow_ink_near", style.shadow_ink_near);
  p.set("u_shadow_ink_far", style.shadow_ink_far);
  p.set("u_occluder_range_m", frame::kOccluderRangeM);
  p.set("u_occluder_falloff_m", style.occluder_falloff_m);
  p.set("u_ink_linear", srgb_to_linear(style.ink_srgb));
  p.set("u_paper_linear", srgb_to_linear(style.paper_srgb));
  fullscreen_.draw();
}

}  // namespace hatchlight::npr
