#include "npr/hatching_pass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "view/frame_view.h"
#include "gl/texture_parameters.h"
#include "scene/gobo.h"

namespace hatchlight::npr {

namespace {

// The spot cone's uniform (shaders/hatching.frag): its edge softened over the outer 3 degrees,
// about a pen stroke's width of gradation at exhibit scale.
constexpr float kSpotSoftEdgeDeg = 3.0f;

glm::vec2 spot_cone(const scene::LightPose& light) {
  if (light.type != scene::LightType::Spot) return {-2.0f, 1.0f};
  const float outer = std::cos(glm::radians(light.spot_half_angle_deg));
  const float inner =
      std::cos(glm::radians(std::max(light.spot_half_angle_deg - kSpotSoftEdgeDeg, 0.0f)));
  return {outer, 1.0f / std::max(inner - outer, 1e-4f)};
}

// Paper to ink in 256 steps, mixed in linear light and stored sRGB-encoded: the shader's
// one fetch replaces a per-pixel pow().
// `paper_rgba` gets entry 0, the colour of no ink, as stored.
gl::Texture make_ink_ramp(const Style& style, std::array<uint8_t, 4>& paper_rgba) {
  constexpr int kSteps = 256;
  glm::vec3 paper = srgb_to_linear(style.paper_srgb), ink = srgb_to_linear(style.ink_srgb);
  std::vector<uint8_t> texels(kSteps * 4);
  for (int i = 0; i < kSteps; ++i) {
    glm::vec3 encoded = linear_to_srgb(glm::mix(paper, ink, float(i) / float(kSteps - 1)));
    for (int c = 0; c < 3; ++c) texels[size_t(i * 4 + c)] = uint8_t(encoded[c] * 255.0f + 0.5f);
    texels[size_t(i * 4 + 3)] = 255;
  }
  for (int c = 0; c < 4; ++c) paper_rgba[size_t(c)] = texels[size_t(c)];
  gl::Texture texture = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, kSteps, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kSteps, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  gl::set_clamped_filter(GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

// The hatching shader's variants (llvmpipe runs both sides of a branch, so each is compiled).
constexpr unsigned kVariantDirectional = 1u;
constexpr unsigned kVariantToneTarget = 2u;
constexpr unsigned kVariantInkCache = 4u;
constexpr unsigned kVariantOutline = 8u;

gl::Program hatching_program(unsigned variant, bool projector, bool environment) {
  auto define = [](const char* name, bool on) {
    return std::string("#define ") + name + (on ? " 1\n" : " 0\n");
  };
  return gl::Program::from_files("fullscreen.vert", "hatching.frag",
                                 define("DIRECTIONAL_LIGHT", (variant & kVariantDirectional) != 0) +
                                     define("TONE_TARGET", (variant & kVariantToneTarget) != 0) +
                                     define("PROJECTOR", projector) +
                                     define("ENVIRONMENT", environment) +
                                     define("INK_CACHE", (variant & kVariantInkCache) != 0) +
                                     define("OUTLINE", (variant & kVariantOutline) != 0));
}

unsigned light_variant(scene::LightType light) {
  return light == scene::LightType::Directional ? kVariantDirectional : 0u;
}

// The built-in slide by its name, or the scene's PNG (its luminance).
gl::Texture make_gobo_texture(const scene::Projector& projector) {
  scene::Picture slide;
  if (projector.gobo_picture) {
    slide = *projector.gobo_picture;
  } else {
    slide = {scene::kGoboSizeTexels, scene::kGoboSizeTexels, scene::gobo_image(projector.gobo)};
  }
  gl::Texture texture = gl::clamped_texture(GL_R8, slide.width_px, slide.height_px, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, slide.width_px, slide.height_px, GL_RED, GL_UNSIGNED_BYTE,
                  slide.texels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

}  // namespace

HatchingPass::HatchingPass(const std::optional<scene::Projector>& projector,
                           const std::optional<scene::Environment>& environment,
                           scene::LightType light)
    : projector_(projector) {
  if (projector_) gobo_ = make_gobo_texture(*projector_);
  if (environment) {
    environment_sh_ = environment->radiance_sh;
    environment_scale_ = environment->intensity / std::numbers::pi_v<float>;
    if (!environment->irradiance_only) backdrop_.emplace(*environment);
  }
  program(light_variant(light) | kVariantOutline);
}

void HatchingPass::link_ink_cache_variant(scene::LightType light) {
  program(light_variant(light) | kVariantOutline | kVariantInkCache);
}

const gl::Program& HatchingPass::program(unsigned variant) {
  auto found = programs_.find(variant);
  if (found == programs_.end()) {
    found = programs_
                .emplace(variant, hatching_program(variant, projector_.has_value(),
                                                   environment_sh_.has_value()))
                .first;
  }
  return found->second;
}

void HatchingPass::draw(const HatchingInputs& inputs, const Style& style, HatchingOutput output) {
  const bool tone_target = output == HatchingOutput::ToneTarget;
  // The ramp first: making it binds (and unbinds) a texture on the active unit.
  if (!ink_ramp_ || style.ink_srgb != ramp_style_.ink_srgb ||
      style.paper_srgb != ramp_style_.paper_srgb) {
    ink_ramp_ = make_ink_ramp(style, paper_rgba_);
    ramp_style_ = style;
    if (backdrop_) backdrop_->invalidate();
  }
  // The ink cache's own pass (if it is made now: the second frame over a G-buffer) before this
  // pass's target and state, so they are set once a frame.
  const GLuint ink_cache =
      tone_target || inputs.surface_rect.empty()
          ? 0
          : ink_cache_.texture_for(inputs.gbuffer, inputs.surface_rect, *inputs.tam,
                                   inputs.outline_edges, inputs.outline_edges_version);
  glBindFramebuffer(GL_FRAMEBUFFER, inputs.target_framebuffer);
  glViewport(0, 0, inputs.gbuffer.width_px, inputs.gbuffer.height_px);
  glDisable(GL_DEPTH_TEST);
  // Background: paper, exactly the ramp's no-ink entry (the tone target: 0, read back as
  // background from the G-buffer's presence).
  glDisable(GL_SCISSOR_TEST);
  if (tone_target) {
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, zero);
  } else {
    glClearColor(float(paper_rgba_[0]) / 255.0f, float(paper_rgba_[1]) / 255.0f,
                 float(paper_rgba_[2]) / 255.0f, float(paper_rgba_[3]) / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (backdrop_) {
      backdrop_->draw({inputs.target_framebuffer, inputs.gbuffer.width_px, inputs.gbuffer.height_px,
                       view::window_to_world(inputs.gbuffer.inverse_view_projection,
                                             inputs.gbuffer.width_px, inputs.gbuffer.height_px),
                       inputs.tam->array_texture(), tonal_art_map_params(style).size_texels,
                       style.ambient_tone},
                      ink_ramp_.get());
    }
  }
  if (inputs.surface_rect.empty()) return;
  glEnable(GL_SCISSOR_TEST);
  glScissor(inputs.surface_rect.x0, inputs.surface_rect.y0, inputs.surface_rect.width(),
            inputs.surface_rect.height());
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0u);
  glStencilFunc(GL_EQUAL, GLint(view::kStencilPresent), view::kStencilPresent);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);

  const bool directional = inputs.light.type == scene::LightType::Directional;
  const bool outline = !tone_target && inputs.outline_edges != 0;
  const gl::Program& p =
      program((directional ? kVariantDirectional : 0u) | (tone_target ? kVariantToneTarget : 0u) |
              (ink_cache != 0 ? kVariantInkCache : 0u) | (outline ? kVariantOutline : 0u));
  p.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, inputs.visibility_texture);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D_ARRAY, inputs.tam->array_texture());
  p.set("u_visibility", 0);
  p.set("u_tam", 1);
  view::bind_gbuffer_inputs(p, inputs.gbuffer, 3);
  p.set("u_window_to_world",
        view::window_to_world(inputs.gbuffer.inverse_view_projection, inputs.gbuffer.width_px,
                              inputs.gbuffer.height_px));
  if (directional) {
    p.set("u_to_light", -glm::normalize(inputs.light.direction));
  } else {
    p.set("u_light_position_m", inputs.light.position_m);
    p.set("u_spot_direction", glm::normalize(inputs.light.direction));
    p.set("u_spot_cone", spot_cone(inputs.light));
  }
  p.set("u_ambient_tone", style.ambient_tone);
  p.set("u_darkest_ink", inputs.tam->darkest_ink());
  p.set("u_inverse_darkest_ink", 1.0f / inputs.tam->darkest_ink());
  p.set("u_shadow_ink_near", style.shadow_ink_near);
  p.set("u_shadow_ink_far", style.shadow_ink_far);
  p.set("u_occluder_scale", view::kOccluderRangeM / style.occluder_falloff_m);
  glActiveTexture(GL_TEXTURE5);
  glBindTexture(GL_TEXTURE_2D, ink_ramp_.get());
  p.set("u_ink_ramp", 5);
  if (outline) {
    if (ink_cache == 0) {  // else the cache holds the mask
      glActiveTexture(GL_TEXTURE2);
      glBindTexture(GL_TEXTURE_2D, inputs.outline_edges);
      p.set("u_outline_edges", 2);
    }
    p.set("u_outline_ink_srgb", inputs.outline_ink_srgb);
  }
  if (ink_cache != 0) {
    glActiveTexture(GL_TEXTURE7);
    glBindTexture(GL_TEXTURE_2D, ink_cache);
    p.set("u_ink_cache", 7);
  }
  if (projector_) {
    glActiveTexture(GL_TEXTURE6);
    glBindTexture(GL_TEXTURE_2D, gobo_.get());
    p.set("u_gobo", 6);
    p.set("u_projector_view_projection", projector_->view_projection());
    p.set("u_projector_position_m", projector_->position_m);
    p.set("u_projector_intensity", projector_->intensity);
  }
  if (environment_sh_) {
    for (size_t i = 0; i < environment_sh_->size(); ++i) {
      const std::string name = "u_environment_sh[" + std::to_string(i) + "]";
      p.set(name.c_str(), (*environment_sh_)[i]);
    }
    p.set("u_environment_scale", environment_scale_);
  }
  fullscreen_.draw();
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace hatchlight::npr
