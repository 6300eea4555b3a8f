#include "shadows/pcss_technique.h"

#include "shadows/scene_preparation.h"

#include <algorithm>
#include <string>

#include "shadows/poisson_disc.h"

namespace hatchlight::shadows {
namespace {

// The widest blocker search and filter, in map texels. The tap counts are fixed, so a wider
// kernel costs cache misses, not taps; but past about a sixth of a 768-texel map 16–64 taps
// are too sparse (noise), and a fitted frustum puts the casters' whole silhouette in the map,
// so a kernel that large is a light far larger than the caster. Measured need: the test's
// 0.3 m disc light 4.5 m over a 0.5 m sphere wants an 80-texel filter at 1024 texels.
constexpr float kMaxSearchRadiusTexels = 160.0f;
constexpr float kMaxFilterRadiusTexels = 128.0f;
// The narrowest filter: zero, so a zero-size light or a contact shadow is the hardware 2×2
// compare of a hard map (contact hardening all the way down).
constexpr float kMinFilterRadiusTexels = 0.0f;
// The receiver plane's depth gradient is exact for any step (planes map to planes); 5 cm
// keeps the differences well above float rounding at exhibit scale.
constexpr float kTangentStepM = 0.05f;
// Map depth per map uv beyond which the receiver plane is not trusted (about 80° tilt at
// exhibit scale): a grazing plane fit over a wide kernel does more harm than none.
constexpr float kMaxDepthSlopePerUv = 4.0f;

}  // namespace

PcssTechnique::PcssTechnique()
    : compare_sampler_(depth_compare_sampler(GL_LINEAR)),
      raw_sampler_(raw_depth_sampler()),
      taps_(poisson_disc(kMaxPoissonTaps)) {}

const gl::Program& PcssTechnique::visibility_program(int blocker_taps, int filter_taps,
                                                     bool directional) {
  const int key = (blocker_taps * (kMaxPoissonTaps + 1) + filter_taps) * 2 + (directional ? 1 : 0);
  auto found = visibility_programs_.find(key);
  if (found == visibility_programs_.end()) {
    std::string defines = "#define BLOCKER_TAPS " + std::to_string(blocker_taps) +
                          "\n#define FILTER_TAPS " + std::to_string(filter_taps) +
                          "\n#define TAP_ARRAY_SIZE " +
                          std::to_string(std::max(blocker_taps, filter_taps)) +
                          "\n#define DIRECTIONAL_LIGHT " + (directional ? "1" : "0") + "\n";
    found = visibility_programs_
                .emplace(key, gl::Program::from_files("fullscreen.vert", "pcss_visibility.frag",
                                                      defines))
                .first;
  }
  return found->second;
}

void PcssTechnique::render_visibility(const view::FrameView& view, const ShadowSettings& settings) {
  if (among_casters_.render_if_needed(view, settings)) return;
  const PcssSettings& pcss = settings.pcss;
  const int map_size_texels = settings.map.map_size_texels;
  frustum_ =
      fit_light_frustum(view.light, view.caster_bounds, view.receiver_bounds, map_size_texels);
  depth_map_.render(view, frustum_, map_size_texels);
  if (begin_receiver_pass(view, frustum_).empty()) return;

  const bool directional = view.light.type == scene::LightType::Directional;
  const int blocker_taps = std::clamp(pcss.blocker_taps, 1, kMaxPoissonTaps);
  const int filter_taps = std::clamp(pcss.filter_taps, 1, kMaxPoissonTaps);
  const gl::Program& p = visibility_program(blocker_taps, filter_taps, directional);
  p.use();
  view::bind_gbuffer_inputs(p, view.gbuffer, 2);
  p.set("u_window_to_world",
        view::window_to_world(view.inverse_view_projection, view.width_px, view.height_px));
  bind_depth_lookup(p, depth_map_.texture(), compare_sampler_.get(), raw_sampler_.get());
  set_light_lookup_uniforms(p, view.light, frustum_, DepthBias{});
  p.set_array("u_taps", taps_.data(), std::max(blocker_taps, filter_taps));

  // The map's width: at unit depth (perspective) or everywhere (orthographic), in metres.
  const float map_width_m = frustum_.texel_m_at_unit_distance * float(map_size_texels);
  // A directional light of radius R at distance D subtends R / D: its penumbra grows by
  // R / D per metre from blocker to receiver, whatever the depth.
  const float light_distance_scale = directional ? 1.0f / pcss.light_distance_m : 1.0f;
  p.set("u_light_radius_uv", pcss.light_radius_m * light_distance_scale / map_width_m);
  p.set("u_near_m", frustum_.near_m);
  const float texel_uv = 1.0f / float(map_size_texels);
  p.set("u_filter_radius_range_uv",
        glm::vec2(kMinFilterRadiusTexels, kMaxFilterRadiusTexels) * texel_uv);
  p.set("u_max_search_radius_uv", kMaxSearchRadiusTexels * texel_uv);
  p.set("u_tangent_step_m", kTangentStepM);
  p.set("u_max_depth_slope", kMaxDepthSlopePerUv);
  p.set("u_inverse_occluder_range_m", 1.0f / view::kOccluderRangeM);
  fullscreen_.draw();
  glBindSampler(0, 0);
  glBindSampler(1, 0);
  end_receiver_pass();
}

void PcssTechnique::use_preparation(const scene::Scene& scene, const ScenePreparation& prepared) {
  depth_map_.use_one_sided_casters(scene, prepared.one_sided_casters);
}

}  // namespace hatchlight::shadows
