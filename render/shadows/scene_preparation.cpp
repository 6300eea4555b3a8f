#include "shadows/scene_preparation.h"

namespace hatchlight::shadows {

ScenePreparation prepare_scene(const scene::Scene& scene) { return {volume_casters(scene)}; }

}  // namespace hatchlight::shadows
