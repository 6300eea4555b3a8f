#pragma once
// What the techniques make from a scene's meshes on the CPU alone, once per scene: a scene
// load makes it on its worker thread and the renderer hands it to each technique it creates
// (ShadowTechnique::use_preparation), so no technique's first run of a new scene does
// per-triangle work on the frame loop.
#include <vector>

#include "scene/scene.h"
#include "shadows/one_sided_casters.h"
#include "shadows/shadow_volume_casters.h"

namespace hatchlight::shadows {

struct ScenePreparation {
  std::vector<VolumeCaster> volume_casters;  // the volume technique's
  // By scene object: which casters' light depth needs only their light-facing side (the
  // shadow-map family's depth pass).
  std::vector<OneSidedCaster> one_sided_casters;
};

ScenePreparation prepare_scene(const scene::Scene& scene);

}  // namespace hatchlight::shadows
