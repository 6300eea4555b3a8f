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
      compare_sampler_(depth_compare_sampler(options_.filtered ? GL_LINEAR : GL_NEAREST)),
      raw_sampler_(raw_depth_sampler()),
      taps_(poisson_disc(kMaxTaps)) {}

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

void ShadowMapTechnique::render_visibility(const frame::FrameView& view) {
  const control::ControlState& controls = *view.controls;
  const int map_size_texels = int(controls.integer("shadow.map_size"));
  frustum_ = fit_light_frustum(view.light, view.caster_bounds, view.receiver_bounds,
                               map_size_texels);
  depth_map_.render(view, frustum_, map_size_texels);
  shaded_rect_ = begin_receiver_pass(view, frustum_);
  if (shaded_rect_.empty()) return;

  const bool directional = view.light.type == scene::LightType::Directional;
  int taps = options_.filtered ? std::clamp(int(controls.integer("pcf.taps")), 1, kMaxTaps) : 1;
  const gl::Program& p = visibility_program(taps, directional);
  p.use();
  frame::bind_gbuffer_inputs(p, view.gbuffer, 2);
  p.set("u_window_to_world", frame::window_to_world(view.inverse_view_projection, view.width_px,
                                                    view.height_px));
  bind_depth_lookup(p, depth_map_.texture(), compare_sampler_.get(), raw_sampler_.get());
  set_light_lookup_uniforms(p, view.light, frustum_,
                            DepthBias{.constant_m = options_.constant_bias_m,
                                      .normal_offset_texels = options_.normal_offset_texels});
  if (taps > 1) {
    p.set_array("u_taps", taps_.data(), taps);
    p.set("u_filter_radius_uv", options_.filter_radius_texels / float(map_size_texels));
  }
  p.set("u_inverse_occluder_range_m", 1.0f / frame::kOccluderRangeM);
  fullscreen_.draw();
  glBindSampler(0, 0);
  glBindSampler(1, 0);
  end_receiver_pass();
}

}  // namespace hatchlight::shadows
