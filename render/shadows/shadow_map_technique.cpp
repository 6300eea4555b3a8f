#include "shadows/shadow_map_technique.h"

#include "shadows/scene_preparation.h"

#include <algorithm>
#include <string>

#include "shadows/poisson_disc.h"

namespace hatchlight::shadows {

ShadowMapTechnique::ShadowMapTechnique(ShadowMapOptions options)
    : options_(options),
      compare_sampler_(depth_compare_sampler(options_.filtered ? GL_LINEAR : GL_NEAREST)),
      raw_sampler_(raw_depth_sampler()),
      taps_(poisson_disc(kMaxPoissonTaps)) {}

const gl::Program& ShadowMapTechnique::visibility_program(int taps, bool directional, bool cube) {
  const int key = taps * 4 + (cube ? 2 : 0) + (directional ? 1 : 0);
  auto found = visibility_programs_.find(key);
  if (found == visibility_programs_.end()) {
    std::string defines = "#define TAP_COUNT " + std::to_string(taps) +
                          "\n#define DIRECTIONAL_LIGHT " + (directional ? "1" : "0") + "\n";
    const char* fragment = cube ? "shadow_cube_visibility.frag" : "shadow_map_visibility.frag";
    found = visibility_programs_
                .emplace(key, gl::Program::from_files("fullscreen.vert", fragment, defines))
                .first;
  }
  return found->second;
}

view::ScreenRect ShadowMapTechnique::prepare_single_map(const view::FrameView& view,
                                                        int map_size_texels, int taps) {
  frustum_ =
      fit_light_frustum(view.light, view.caster_bounds, view.receiver_bounds, map_size_texels);
  depth_map_.render(view, frustum_, map_size_texels);
  const view::ScreenRect rect = begin_receiver_pass(view, frustum_);
  if (rect.empty()) return rect;
  const gl::Program& p =
      visibility_program(taps, view.light.type == scene::LightType::Directional, false);
  p.use();
  bind_depth_lookup(p, depth_map_.texture(), compare_sampler_.get(), raw_sampler_.get());
  return rect;
}

view::ScreenRect ShadowMapTechnique::prepare_cube_map(const view::FrameView& view,
                                                      int map_size_texels, int taps) {
  const CubeFrustum cube =
      fit_cube_frustum(view.light, view.caster_bounds, view.receiver_bounds, map_size_texels);
  if (!cube_map_) cube_map_.emplace();
  cube_map_->render(view, cube, map_size_texels);
  // The lookup uniforms need only the depth range and texel size.
  frustum_ = LightFrustum{};
  frustum_.near_m = cube.near_m;
  frustum_.far_m = cube.far_m;
  frustum_.texel_m_at_unit_distance = cube.texel_m_at_unit_distance;
  const view::ScreenRect rect = begin_receiver_pass(view, view.receiver_rect);
  if (rect.empty()) return rect;
  const gl::Program& p = visibility_program(taps, false, true);
  p.use();
  for (GLuint unit : {0u, 1u}) {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map_->texture());
    glBindSampler(unit, unit == 0 ? compare_sampler_.get() : raw_sampler_.get());
  }
  p.set("u_shadow_cube_compare", 0);
  p.set("u_shadow_cube_depth", 1);
  return rect;
}

void ShadowMapTechnique::render_visibility(const view::FrameView& view,
                                           const ShadowSettings& settings) {
  const int map_size_texels = settings.map.map_size_texels;
  const int taps = options_.filtered ? std::clamp(settings.pcf.taps, 1, kMaxPoissonTaps) : 1;
  used_cube_map_ = needs_cube_map(view.light, view.caster_bounds);
  shaded_rect_ = used_cube_map_ ? prepare_cube_map(view, map_size_texels, taps)
                                : prepare_single_map(view, map_size_texels, taps);
  if (shaded_rect_.empty()) return;

  const gl::Program& p =
      visibility_program(taps, view.light.type == scene::LightType::Directional, used_cube_map_);
  view::bind_gbuffer_inputs(p, view.gbuffer, 2);
  p.set("u_window_to_world",
        view::window_to_world(view.inverse_view_projection, view.width_px, view.height_px));
  set_light_lookup_uniforms(p, view.light, frustum_,
                            DepthBias{.constant_m = options_.constant_bias_m,
                                      .normal_offset_texels = options_.normal_offset_texels});
  if (taps > 1) {
    p.set_array("u_taps", taps_.data(), taps);
    p.set("u_filter_radius_uv", options_.filter_radius_texels / float(map_size_texels));
  }
  p.set("u_inverse_occluder_range_m", 1.0f / view::kOccluderRangeM);
  fullscreen_.draw();
  glBindSampler(0, 0);
  glBindSampler(1, 0);
  end_receiver_pass();
}

bool AmongCastersStandIn::render_if_needed(const view::FrameView& view,
                                           const ShadowSettings& settings) {
  if (!needs_cube_map(view.light, view.caster_bounds)) return false;
  if (!pcf_) pcf_.emplace(ShadowMapOptions{});
  pcf_->render_visibility(view, settings);
  return true;
}

void ShadowMapTechnique::use_preparation(const scene::Scene& scene,
                                         const ScenePreparation& prepared) {
  depth_map_.use_one_sided_casters(scene, prepared.one_sided_casters);
}

}  // namespace hatchlight::shadows
