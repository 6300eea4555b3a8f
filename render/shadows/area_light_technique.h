#pragma once
// Technique `area`: accumulated area-light shadows after Heckbert and Herf (1997). The light
// is a disc of radius light.radius, or a rectangle of that half-width (the scene's
// light.area_shape), facing the scene (a point light's is centred on it and faces its orbit
// centre; a directional light's is light.distance away, so it subtends light.radius /
// light.distance). `area.samples` = N stratified points on it (Hammersley; the concentric
// map for the disc), each a hard shadow map fitted, rendered and tested; the
// blocked tests are counted exactly (one 8-bit unit per sample, additive blending, two
// channels: up to 510 samples) and the visibility is 1 − blocked / N.
//
// Trade-offs. Handles: the true area-light shadow of any geometry — overlapping blockers at
// different depths, inner penumbrae, umbrae that shrink and vanish — converging to the exact
// reference as N grows (error ~ 1/N in the penumbra for stratified points); light.radius = 0
// is exactly the hard `map`. Costs: N × (a light depth pass over every caster + one receiver
// pass with one tap) + one resolve pass: linear in N, in triangles and in pixels — N = 16 is
// about 16 `map` frames; memory one depth map and one RGBA8 screen target whatever N. Fails:
// with few samples the penumbra is N discrete overlapping hard shadows (banding, no noise to
// hide it), each sample keeps `map`'s aliasing and bias limits, and the hatch cannot thin with
// occluder distance (G = 0: an average of N maps has no single occluder); a point light among
// its casters (beyond one map's 120° cone) is drawn by the cube-mapped `pcf` instead
// (AmongCastersStandIn: hard-edged there; N cube maps a frame would cost 6N caster passes).
#include "control/technique_names.h"
#include "gl/fullscreen_triangle.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "shadows/light_depth_map.h"
#include "shadows/shadow_map_technique.h"
#include "shadows/shadow_technique.h"

namespace hatchlight::shadows {

class AreaLightTechnique final : public ShadowTechnique {
 public:
  AreaLightTechnique();
  std::string_view name() const override { return control::kAreaTechnique; }
  void render_visibility(const view::FrameView& view, const ShadowSettings& settings) override;
  // Culls the back faces of closed casters in the light depth pass (one_sided_casters.h).
  void use_preparation(const scene::Scene& scene, const ScenePreparation& prepared) override;

 private:
  // The blocked-count target: an RGBA8 screen texture sharing the visibility target's
  // stencil, so each sample's pass shades only receiver pixels.
  void ensure_count_target(const view::FrameView& view);
  const gl::Program& sample_program(bool directional) const;

  gl::Program point_sample_program_;
  gl::Program directional_sample_program_;
  gl::Program resolve_program_;
  LightDepthMap depth_map_;
  gl::Sampler compare_sampler_;
  gl::Texture count_texture_;
  gl::Framebuffer count_framebuffer_;
  int count_width_px_ = 0;
  int count_height_px_ = 0;
  GLuint count_stencil_ = 0;  // the visibility target's stencil object now attached
  gl::FullscreenTriangle fullscreen_;
  AmongCastersStandIn among_casters_;
};

}  // namespace hatchlight::shadows
