#include "shadows/scene_preparation.h"

namespace hatchlight::shadows {

ScenePreparation prepare_scene(const scene::Scene& scene) {
  ScenePreparation prepared{volume_casters(scene), {}};
  prepared.one_sided_casters = one_sided_casters(scene, prepared.volume_casters);
  return prepared;
}

}  // namespace hatchlight::shadows
