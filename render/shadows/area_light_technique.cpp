#include "shadows/area_light_technique.h"

#include "shadows/scene_preparation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "shadows/area_samples.h"
#include "shadows/light_frustum_fit.h"

namespace hatchlight::shadows {
namespace {

constexpr int kMaxSamples = 256;  // the control's range; two 8-bit channels count up to 510
constexpr int kSamplesPerChannel = 255;

// The point light this sample of the area light is; `light_point` in units of its radius.
scene::LightPose sample_pose(const scene::LightPose& centre, float radius_m, float distance_m,
                             const glm::vec3& tangent, const glm::vec3& bitangent,
                             const glm::vec2& light_point) {
  scene::LightPose pose = centre;
  const glm::vec3 offset_m = radius_m * (light_point.x * tangent + light_point.y * bitangent);
  if (centre.type == scene::LightType::Directional) {
    pose.direction = glm::normalize(centre.direction * distance_m - offset_m);
  } else {
    pose.position_m = centre.position_m + offset_m;
  }
  return pose;
}

}  // namespace

AreaLightTechnique::AreaLightTechnique()
    : point_sample_program_(gl::Program::from_files(
          "fullscreen.vert", "area_sample_visibility.frag", "#define DIRECTIONAL_LIGHT 0\n")),
      directional_sample_program_(gl::Program::from_files(
          "fullscreen.vert", "area_sample_visibility.frag", "#define DIRECTIONAL_LIGHT 1\n")),
      resolve_program_(gl::Program::from_files("fullscreen.vert", "area_resolve.frag")),
      compare_sampler_(depth_compare_sampler(GL_NEAREST)) {}

const gl::Program& AreaLightTechnique::sample_program(bool directional) const {
  return directional ? directional_sample_program_ : point_sample_program_;
}

void AreaLightTechnique::ensure_count_target(const view::FrameView& view) {
  glBindFramebuffer(GL_FRAMEBUFFER, view.visibility_framebuffer);
  GLint stencil_type = GL_NONE, stencil_name = 0;
  glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &stencil_type);
  if (stencil_type != GL_NONE) {
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &stencil_name);
  }
  if (view.width_px == count_width_px_ && view.height_px == count_height_px_ &&
      GLuint(stencil_name) == count_stencil_) {
    return;
  }
  count_texture_ = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, count_texture_.get());
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, view.width_px, view.height_px);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  count_framebuffer_ = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, count_framebuffer_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, count_texture_.get(),
                         0);
  // The visibility target's stencil (a copy of the G-buffer's): only stencil bits are used (no
  // depth test), so it is attached as stencil whether it is packed with depth or not.
  if (stencil_type == GL_RENDERBUFFER) {
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              GLuint(stencil_name));
  } else if (stencil_type == GL_TEXTURE) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_TEXTURE_2D,
                           GLuint(stencil_name), 0);
  }
  count_width_px_ = view.width_px;
  count_height_px_ = view.height_px;
  count_stencil_ = GLuint(stencil_name);
}

void AreaLightTechnique::render_visibility(const view::FrameView& view,
                                           const ShadowSettings& settings) {
  if (among_casters_.render_if_needed(view, settings)) return;
  const int map_size_texels = settings.map.map_size_texels;
  const float radius_m = settings.area.light_radius_m;
  // A zero-size light is one point: every sample would be the same hard map.
  const int samples = radius_m > 0.0f ? std::clamp(settings.area.samples, 1, kMaxSamples) : 1;
  const float distance_m = settings.area.light_distance_m;
  const bool directional = view.light.type == scene::LightType::Directional;
  const scene::Aabb& casters = view.caster_bounds;
  const scene::Aabb& receivers = view.receiver_bounds;
  glm::vec3 tangent, bitangent;
  scene::perpendicular_basis(glm::normalize(view.light.direction), tangent, bitangent);
  // One sample (or a zero radius) is the light's centre, the hard shadow of the point light.
  const std::vector<glm::vec2> light_points =
      samples == 1 ? std::vector<glm::vec2>{glm::vec2(0.0f)}
                   : stratified_area_points(view.light.area_shape, view.light.area_aspect, samples);

  ensure_count_target(view);
  glBindFramebuffer(GL_FRAMEBUFFER, count_framebuffer_.get());
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  const gl::Program& p = sample_program(directional);
  for (int i = 0; i < samples; ++i) {
    const scene::LightPose pose =
        sample_pose(view.light, radius_m, distance_m, tangent, bitangent, light_points[size_t(i)]);
    const LightFrustum frustum = fit_light_frustum(pose, casters, receivers, map_size_texels);
    depth_map_.render(view, frustum, map_size_texels);
    // Outside this sample's frustum nothing is blocked: the count stays as it is.
    const view::ScreenRect rect = view::intersect(
        view.receiver_rect,
        view::project_to_screen(view::frustum_corners(frustum.view_projection),
                                view.view_projection, view.width_px, view.height_px));
    if (rect.empty()) continue;
    glBindFramebuffer(GL_FRAMEBUFFER, count_framebuffer_.get());
    glViewport(0, 0, view.width_px, view.height_px);
    glDisable(GL_DEPTH_TEST);
    enable_receiver_stencil(rect);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    const bool first_channel = i < kSamplesPerChannel;
    glColorMask(first_channel, !first_channel, GL_FALSE, GL_FALSE);
    p.use();
    view::bind_gbuffer_inputs(p, view.gbuffer, 1);
    p.set("u_window_to_world",
          view::window_to_world(view.inverse_view_projection, view.width_px, view.height_px));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, depth_map_.texture());
    glBindSampler(0, compare_sampler_.get());
    p.set("u_shadow_compare", 0);
    set_light_lookup_uniforms(p, pose, frustum, DepthBias{});
    fullscreen_.draw();
    glBindSampler(0, 0);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    end_receiver_pass();
  }

  // Resolve: counts to visibility on the receiver pixels; everything else cleared to lit.
  if (begin_receiver_pass(view, view.receiver_rect).empty()) return;
  resolve_program_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, count_texture_.get());
  resolve_program_.set("u_blocked_counts", 0);
  resolve_program_.set("u_units_per_sample", float(kSamplesPerChannel) / float(samples));
  fullscreen_.draw();
  end_receiver_pass();
}

void AreaLightTechnique::use_preparation(const scene::Scene& scene,
                                         const ScenePreparation& prepared) {
  depth_map_.use_one_sided_casters(scene, prepared.one_sided_casters);
}

}  // namespace hatchlight::shadows
