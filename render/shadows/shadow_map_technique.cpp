#include "shadows/shadow_map_technique.h"

#include <algorithm>
#include <string>

#include "shadows/poisson_disc.h"

namespace hatchlight::shadows {
namespace {
constexpr int kMaxTaps = 64;
}

ShadowMapTechnique::ShadowMapTechnique(ShadowMapOptions options)
    : options_(options),
      depth_program_(gl::Program::from_files("shadow_depth.vert", "shadow_depth.frag")),
      compare_sampler_(gl::Sampler::create()),
      raw_sampler_(gl::Sampler::create()),
      taps_(poisson_disc(kMaxTaps)) {
  GLenum filter = options_.filtered ? GL_LINEAR : GL_NEAREST;
  GLuint compare = compare_sampler_.get();
  glSamplerParameteri(compare, GL_TEXTURE_MIN_FILTER, filter);
  glSamplerParameteri(compare, GL_TEXTURE_MAG_FILTER, filter);
  glSamplerParameteri(compare, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(compare, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(compare, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glSamplerParameteri(compare, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  GLuint raw = raw_sampler_.get();
  glSamplerParameteri(raw, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glSamplerParameteri(raw, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glSamplerParameteri(raw, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(raw, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

const gl::Program& ShadowMapTechnique::visibility_program(int taps) {
  auto found = visibility_programs_.find(taps);
  if (found == visibility_programs_.end()) {
    std::string defines = "#define TAP_COUNT " + std::to_string(taps);
    found = visibility_programs_
                .emplace(taps, gl::Program::from_files("fullscreen.vert",
                                                       "shadow_map_visibility.frag", defines))
                .first;
  }
  return found->second;
}

void ShadowMapTechnique::ensure_map(int size_texels) {
  if (size_texels == map_size_texels_) return;
  depth_texture_ = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, depth_texture_.get());
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT24, size_texels, size_texels);
  glBindTexture(GL_TEXTURE_2D, 0);
  depth_framebuffer_ = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, depth_framebuffer_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_texture_.get(),
                         0);
  GLenum none = GL_NONE;
  glDrawBuffers(1, &none);
  glReadBuffer(GL_NONE);
  map_size_texels_ = size_texels;
}

void ShadowMapTechnique::render_visibility(const frame::FrameView& view) {
  const control::ControlState& controls = *view.controls;
  ensure_map(int(controls.integer("shadow.map_size")));
  frustum_ = fit_light_frustum(view.light, view.scene->bounds(true, false),
                               view.scene->bounds(false, true), map_size_texels_);

  // Pass 1: caster depth from the light. Front and back faces both: closed and open
  // casters alike, the bias handles acne.
  glBindFramebuffer(GL_FRAMEBUFFER, depth_framebuffer_.get());
  glViewport(0, 0, map_size_texels_, map_size_texels_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClear(GL_DEPTH_BUFFER_BIT);
  depth_program_.use();
  depth_program_.set("u_light_view_projection", frustum_.view_projection);
  view.gpu_scene->draw(frame::DrawSet::Casters,
                       [&](const frame::DrawnObject& object) {
                         depth_program_.set("u_model", object.model);
                       });

  // Pass 2: visibility of every visible surface pixel, full screen over the G-buffer.
  glBindFramebuffer(GL_FRAMEBUFFER, view.visibility_framebuffer);
  glViewport(0, 0, view.width_px, view.height_px);
  glDisable(GL_DEPTH_TEST);
  int taps = options_.filtered ? std::clamp(int(controls.integer("pcf.taps")), 1, kMaxTaps) : 1;
  const gl::Program& p = visibility_program(taps);
  p.use();
  frame::bind_gbuffer_inputs(p, view.gbuffer, 2);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, depth_texture_.get());
  glBindSampler(0, compare_sampler_.get());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, depth_texture_.get());
  glBindSampler(1, raw_sampler_.get());
  p.set("u_shadow_compare", 0);
  p.set("u_shadow_depth", 1);
  p.set("u_light_view_projection", frustum_.view_projection);
  p.set("u_light_position_m", view.light.position_m);
  p.set("u_light_direction", view.light.direction);
  p.set("u_directional", int(view.light.type == scene::LightType::Directional));
  p.set("u_constant_bias_m", options_.constant_bias_m);
  p.set("u_normal_offset_texels", options_.normal_offset_texels);
  p.set("u_texel_m_at_unit_distance", frustum_.texel_m_at_unit_distance);
  p.set("u_light_near_m", frustum_.near_m);
  p.set("u_light_far_m", frustum_.far_m);
  p.set_array("u_taps", taps_.data(), taps);
  p.set("u_filter_radius_texels", options_.filter_radius_texels);
  p.set("u_map_size_texels", float(map_size_texels_));
  p.set("u_occluder_range_m", frame::kOccluderRangeM);
  fullscreen_.draw();
  glBindSampler(0, 0);
  glBindSampler(1, 0);
}

}  // namespace hatchlight::shadows
