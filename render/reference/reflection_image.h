#pragma once
// The exact visibility seen in mirrors (scene/mirror_planes.h), one bounce: for each pixel
// centre whose visible surface is a mirror face the camera sees the front of, the camera ray
// reflected there and cast on; the light's visibility at what it hits. The renderer's format:
// rows bottom to top, 1 lit … 0 shadowed, −1 off the mirrors and where a mirror shows nothing
// (`render --aux reflection`).
#include <vector>

#include "reference/visibility_image.h"

namespace hatchlight::reference {

// `hits`: visible_surfaces(scene, camera). Uses every core.
std::vector<float> reflection_visibility(const scene::Scene& scene, const CameraView& camera,
                                         std::span<const SurfaceHit> hits,
                                         const ReferenceLight& light,
                                         const LightSampling& sampling);
// The same from the camera alone.
std::vector<float> reflection_visibility(const scene::Scene& scene, const CameraView& camera,
                                         const ReferenceLight& light,
                                         const LightSampling& sampling);

}  // namespace hatchlight::reference
