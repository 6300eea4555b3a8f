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

const gl::Program& ShadowMapTechnique::visibility_program(int taps, bool directional) {
  const int key = taps * 2 + (directional ? 1 : 0);
  auto found = visibility_programs_.find(key);
  if (found == visibility_programs_.end()) {
    std::string defines = "#define TAP_COUNT " + std::to_string(taps) +
                          "\n#define DIRECTIONAL_LIGHT " + (directional ? "1" : "0") + "\n";
    found = visibility_programs_
                .emplace(key, gl::Program::from_files("fullscreen.vert",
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

  // Pass 2: visibility. Cleared to lit; shaded only where a shadow can be: receiver pixels
  // (stencil) inside the screen bounds of the light frustum — every receiver point outside
  // it reads "outside the map", lit — intersected with the receivers' bounds.
  glBindFramebuffer(GL_FRAMEBUFFER, view.visibility_framebuffer);
  glViewport(0, 0, view.width_px, view.height_px);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(1.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const frame::ScreenRect rect = frame::intersect(
      view.receiver_rect, frame::project_to_screen(frame::frustum_corners(frustum_.view_projection),
                                                   view.view_projection, view.width_px,
                                                   view.height_px));
  shaded_rect_ = rect;
  if (rect.empty()) return;
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x0, rect.y0, rect.width(), rect.height());
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0u);
  const GLuint receiver = frame::kStencilPresent | frame::kStencilReceiver;
  glStencilFunc(GL_EQUAL, GLint(receiver), receiver);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);

  const bool directional = view.light.type == scene::LightType::Directional;
  int taps = options_.filtered ? std::clamp(int(controls.integer("pcf.taps")), 1, kMaxTaps) : 1;
  const gl::Program& p = visibility_program(taps, directional);
  p.use();
  frame::bind_gbuffer_inputs(p, view.gbuffer, 2);
  p.set("u_window_to_world", frame::window_to_world(view.inverse_view_projection, view.width_px,
                                                    view.height_px));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, depth_texture_.get());
  glBindSampler(0, compare_sampler_.get());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, depth_texture_.get());
  glBindSampler(1, raw_sampler_.get());
  p.set("u_shadow_compare", 0);
  p.set("u_shadow_depth", 1);
  // NDC -> [0, 1] folded into the light's matrix.
  const glm::mat4 to_texture(0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f,
                             0.0f, 0.5f, 0.5f, 0.5f, 1.0f);
  p.set("u_light_texture_matrix", to_texture * frustum_.view_projection);
  const float normal_offset_m = options_.normal_offset_texels * frustum_.texel_m_at_unit_distance;
  const float near_m = frustum_.near_m, far_m = frustum_.far_m;
  if (directional) {
    p.set("u_to_light", -glm::normalize(view.light.direction));
    p.set("u_normal_offset_m", normal_offset_m);
    p.set("u_depth_to_m", glm::vec3(near_m, far_m, far_m - near_m));
  } else {
    p.set("u_light_position_m", view.light.position_m);
    p.set("u_normal_offset_per_m", normal_offset_m);
    p.set("u_depth_to_m", glm::vec3(near_m * far_m, far_m, far_m - near_m));
  }
  p.set("u_constant_bias_m", options_.constant_bias_m);
  if (taps > 1) {
    p.set_array("u_taps", taps_.data(), taps);
    p.set("u_filter_radius_uv", options_.filter_radius_texels / float(map_size_texels_));
  }
  p.set("u_inverse_occluder_range_m", 1.0f / frame::kOccluderRangeM);
  fullscreen_.draw();
  glBindSampler(0, 0);
  glBindSampler(1, 0);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace hatchlight::shadows
