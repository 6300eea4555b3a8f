#pragma once
// Technique `pcss`: percentage-closer soft shadows (Fernando 2005) from the light's one depth
// map. Per receiver pixel: a blocker search (`pcss.blocker_samples` raw depth taps over the
// region through which the receiver sees the light), the penumbra width from similar
// triangles in linear light depth, w = (d_receiver − d_blocker) · 2·light.radius / d_blocker,
// then `pcss.filter_samples` rotated Poisson PCF taps (each a hardware 2×2 compare) over it.
//
// Search region: a blocker can shadow the receiver only inside the cone from the receiver to
// the light's disc; the cone is widest at the map's near plane (the casters' nearest depth),
// where it has radius R·(d_r − near)/d_r, i.e. R·(d_r − near)/(d_r·near) in map widths at
// unit depth: so the search grows with the light's size and shrinks for receivers close to
// the casters. Directional lights (angular radius light.radius / light.distance): search
// R/D·(d_r − near), penumbra R/D·(d_r − d_b), in metres across the orthographic map. Depth
// compares use a receiver-plane depth bias (the tangent plane's map-depth gradient, exact for
// planes) so wide kernels on tilted receivers do not self-shadow. Search clamped to 160 and
// filter to 128 texels; no blocker found → lit, computed without dividing by zero.
//
// Trade-offs. Handles: contact hardening — penumbrae grow with the distance from blocker to
// receiver and vanish where the occluder touches it — from one depth render, at a cost that
// does not grow with the light's size. Costs: one depth pass like `map`, plus blocker + filter
// taps per receiver pixel (defaults 16 + 16: about twice a 16-tap `pcf`); light.radius = 0
// costs the same as any radius. Fails: the blocker depth is one average, so where blockers at
// different depths overlap (a near and a far occluder over one receiver) the penumbra takes a
// wrong width in between; the map holds only the nearest surface, so an inner penumbra hidden
// behind the silhouette (light leaking under a wide occluder) is missed and umbrae of large
// lights come out too big; filter radius clamped to kMaxFilterRadiusTexels, so very large
// lights or far receivers are under-blurred; Poisson noise where taps are few; one map holds
// at most a 120° cone, so a point light among its casters is drawn by the cube-mapped `pcf`
// (AmongCastersStandIn: hard-edged there).
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "control/technique_names.h"
#include "gl/fullscreen_triangle.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "shadows/light_depth_map.h"
#include "shadows/light_frustum_fit.h"
#include "shadows/shadow_map_technique.h"
#include "shadows/shadow_technique.h"

namespace hatchlight::shadows {

class PcssTechnique final : public ShadowTechnique {
 public:
  PcssTechnique();
  std::string_view name() const override { return control::kPcssTechnique; }
  void render_visibility(const view::FrameView& view, const ShadowSettings& settings) override;
  // Culls the back faces of closed casters in the light depth pass (one_sided_casters.h).
  void use_preparation(const scene::Scene& scene, const ScenePreparation& prepared) override;

  const LightFrustum& frustum() const { return frustum_; }

 private:
  // One program per (blocker taps, filter taps, light type), compiled on first use and kept:
  // compiled-in counts, as in ShadowMapTechnique (uniform counts: 50 -> 62 ms a frame at
  // 1280×720 on llvmpipe, measured).
  const gl::Program& visibility_program(int blocker_taps, int filter_taps, bool directional);

  std::map<int, gl::Program> visibility_programs_;
  LightDepthMap depth_map_;
  gl::Sampler compare_sampler_;
  gl::Sampler raw_sampler_;
  std::vector<glm::vec2> taps_;
  gl::FullscreenTriangle fullscreen_;
  LightFrustum frustum_;
  AmongCastersStandIn among_casters_;
};

}  // namespace hatchlight::shadows
