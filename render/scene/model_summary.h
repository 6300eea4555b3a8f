#pragma once
// What became of an object's model file: kept on the object (scene.h) for `hatchlight prepare`,
// the log, and the techniques that care whether a mesh is closed.
#include <string>

#include "scene/mesh_repair.h"

namespace hatchlight::scene {

struct ModelSummary {
  std::string path;  // as the scene resolved it
  RepairReport repair;
  bool from_cache = false;
  double prepare_s = 0.0;      // import and preparation, or reading the cache
  float strokes_per_m = 0.0f;  // its hatch charts' density: a simplified mesh's are made again
};

}  // namespace hatchlight::scene
