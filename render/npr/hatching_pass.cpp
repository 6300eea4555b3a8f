#include "npr/hatching_pass.h"

#include <vector>

#include "frame/frame_view.h"

namespace hatchlight::npr {
namespace {

// Paper to ink in 256 steps, mixed in linear light and stored sRGB-encoded: the shader's
// one fetch replaces a per-pixel pow().
gl::Texture make_ink_ramp(const Style& style) {
  constexpr int kSteps = 256;
  glm::vec3 paper = srgb_to_linear(style.paper_srgb), ink = srgb_to_linear(style.ink_srgb);
  std::vector<uint8_t> texels(kSteps * 4);
  for (int i = 0; i < kSteps; ++i) {
    glm::vec3 encoded = linear_to_srgb(glm::mix(paper, ink, float(i) / float(kSteps - 1)));
    for (int c = 0; c < 3; ++c) texels[size_t(i * 4 + c)] = uint8_t(encoded[c] * 255.0f + 0.5f);
    texels[size_t(i * 4 + 3)] = 255;
  }
  gl::Texture texture = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, kSteps, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kSteps, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

}  // namespace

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
  glBindTexture(GL_TEXTURE_2D_ARRAY, tam_.array_texture());
  p.set("u_visibility", 0);
  p.set("u_tam", 1);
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
  if (!ink_ramp_ || style.ink_srgb != ramp_style_.ink_srgb ||
      style.paper_srgb != ramp_style_.paper_srgb) {
    ink_ramp_ = make_ink_ramp(style);
    ramp_style_ = style;
  }
  glActiveTexture(GL_TEXTURE5);
  glBindTexture(GL_TEXTURE_2D, ink_ramp_.get());
  p.set("u_ink_ramp", 5);
  fullscreen_.draw();
}

}  // namespace hatchlight::npr
