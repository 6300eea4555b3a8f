#pragma once
// The exact visibility image: for each pixel centre of the camera, the visible surface and
// how much of the light it sees, in the renderer's visibility format (docs/architecture.md,
// "Formats"): rows bottom to top, 1 lit … 0 shadowed, −1 where no surface is hit.
#include <cstdint>
#include <span>
#include <vector>

#include "reference/light_visibility.h"
#include "scene/scene.h"

namespace hatchlight::reference {

struct CameraView {
  int width_px = 1280;
  int height_px = 720;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
};

inline constexpr float kBackgroundVisibility = -1.0f;

// Shadow rays start this fraction of the scene's scale off the surface. The scale is the
// larger of the scene's bounding-box diagonal and its farthest coordinate from the origin
// (float spacing grows with both): 1e-6 is about 8 float steps at that magnitude, above the
// rounding of a hit point rebuilt from barycentrics, and far below any modelled detail
// (1e-2 m detail in a 1e4 m scene still gets an offset under 2e-2 m).
inline constexpr float kShadowRayOffsetPerSceneScale = 1e-6f;

// Shadow-ray offset in metres for `scene` (see kShadowRayOffsetPerSceneScale).
float shadow_ray_offset_m(const scene::Scene& scene);

// Pixel (i, j), j from the bottom row, is sampled at NDC ((i + ½)/W·2 − 1, (j + ½)/H·2 − 1),
// between the near and far planes. Every object is seen; objects that do not receive shadows
// read 1; objects that cast shadows block. Uses every core.
std::vector<float> render_visibility(const scene::Scene& scene, const CameraView& camera,
                                     const ReferenceLight& light, const LightSampling& sampling);

inline constexpr int32_t kNoObject = -1;

// What the camera sees at a pixel centre: the object (index into scene.objects, kNoObject for
// none), the point hit and its geometric normal facing the camera.
struct SurfaceHit {
  int32_t object = kNoObject;
  glm::vec3 point_m{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
};

// The surfaces seen through each pixel centre (the rays of render_visibility). Uses every core.
std::vector<SurfaceHit> visible_surfaces(const scene::Scene& scene, const CameraView& camera);

// The shadow rays' BVH over the scene's casters (built once; the light may move).
LightVisibility scene_casters(const scene::Scene& scene);

// The light's visibility at each hit (kBackgroundVisibility where none; 1 on objects that do
// not receive shadows): render_visibility without the camera rays or the casters' BVH, for
// callers that keep both while the light moves. `hits`: an image `width_px` wide, as
// visible_surfaces makes it; `shadows`: scene_casters(scene). Uses every core.
std::vector<float> surface_visibility(const scene::Scene& scene, const LightVisibility& shadows,
                                      std::span<const SurfaceHit> hits, int width_px,
                                      const ReferenceLight& light, const LightSampling& sampling);

}  // namespace hatchlight::reference
