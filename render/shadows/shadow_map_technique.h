#pragma once
// Techniques `map` (hard) and `pcf` (percentage-closer filtered) — one unit, two presets.
//
// Trade-offs: one depth render from the light plus one to N taps per receiver pixel.
// `map` is the cheapest and sharpest but aliases (stair steps at texel size); `pcf` softens
// edges with rotated Poisson taps, each tap a hardware 2×2 depth compare, at a cost that
// grows with taps. A point light among its casters (more than a 120° cone of them) gets a
// depth cube map instead of one map: six caster renders instead of one, and a cube lookup
// per tap. Both fail at grazing light, where bias trades acne for peter-panning.
#include <map>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "control/technique_names.h"
#include "gl/fullscreen_triangle.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "shadows/light_cube_depth_map.h"
#include "shadows/light_depth_map.h"
#include "shadows/light_frustum_fit.h"
#include "shadows/shadow_technique.h"

namespace hatchlight::shadows {

struct ShadowMapOptions {
  bool filtered = true;  // pcf: Poisson taps with hardware 2×2 compare; map: 1 NEAREST tap
  float constant_bias_m = 0.01f;      // towards the light
  float normal_offset_texels = 1.5f;  // along the normal, scaled by slope
  float filter_radius_texels = 1.5f;
};

class ShadowMapTechnique final : public ShadowTechnique {
 public:
  explicit ShadowMapTechnique(ShadowMapOptions options);
  std::string_view name() const override {
    return options_.filtered ? control::kPcfTechnique : control::kMapTechnique;
  }
  void render_visibility(const view::FrameView& view, const ShadowSettings& settings) override;
  // Culls the back faces of closed casters in the light depth pass (one_sided_casters.h).
  void use_preparation(const scene::Scene& scene, const ScenePreparation& prepared) override;

  // The frustum of the last frame (tests and the bench read it); with a cube map, its depth
  // range and texel size.
  const LightFrustum& frustum() const { return frustum_; }
  bool used_cube_map() const { return used_cube_map_; }
  // The screen rectangle the last visibility pass shaded (outside it: cleared to lit).
  const view::ScreenRect& shaded_rect() const { return shaded_rect_; }

 private:
  // One program per tap count, light type and map kind, compiled on first use and kept. The
  // count is compiled in because a loop over a uniform count costs a fifth more on llvmpipe
  // (1280×720, 8 taps: 30 -> 36 ms a frame; 32 taps: 47-56 -> 57-76 ms, measured); the price
  // is one compile the first time a count is used.
  const gl::Program& visibility_program(int taps, bool directional, bool cube);
  // The depth pass and visibility set-up of either map kind; returns the shaded rectangle.
  view::ScreenRect prepare_single_map(const view::FrameView& view, int map_size_texels, int taps);
  view::ScreenRect prepare_cube_map(const view::FrameView& view, int map_size_texels, int taps);

  ShadowMapOptions options_;
  std::map<int, gl::Program> visibility_programs_;
  LightDepthMap depth_map_;
  std::optional<LightCubeDepthMap> cube_map_;  // created the first time a light needs one
  gl::Sampler compare_sampler_;
  gl::Sampler raw_sampler_;
  std::vector<glm::vec2> taps_;
  gl::FullscreenTriangle fullscreen_;
  LightFrustum frustum_;
  view::ScreenRect shaded_rect_;
  bool used_cube_map_ = false;
};

// For the techniques whose one light map cannot hold a point light among its casters (pcss,
// area): the cube-mapped `pcf` draws those frames instead, so their shadows are there, with
// pcf's fixed-width edge in place of a penumbra.
class AmongCastersStandIn {
 public:
  // Draws this frame's visibility and returns true when the light needs a cube map.
  bool render_if_needed(const view::FrameView& view, const ShadowSettings& settings);

 private:
  std::optional<ShadowMapTechnique> pcf_;  // created the first time a light needs it
};

}  // namespace hatchlight::shadows
