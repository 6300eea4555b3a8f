#pragma once
// A model file made ready to draw: read from the cache when the cache holds this very file,
// else imported (model_import.h), repaired (mesh_repair.h), given crease normals
// (mesh_normals.h) and cached. Placement (units, axes, hatch coordinates) comes after, per
// object (model_object.h), so one cached file serves every scene that uses the model.
#include <string>

#include "control/util/result.h"
#include "scene/model_cache.h"
#include "scene/model_import.h"

namespace hatchlight::scene {

struct ModelLoadOptions {
  ModelLimits limits;
  std::string cache_dir = model_cache_dir();  // empty: no cache
};

struct PreparedModel {
  CachedModel model;
  bool from_cache = false;
  double seconds = 0.0;  // reading it: import and preparation, or the cache
};

// The error names no path ("truncated: ...", "nothing to draw: ..."): the caller adds it.
control::Result<PreparedModel, std::string> load_prepared_model(const std::string& path,
                                                                const ModelLoadOptions& options);

}  // namespace hatchlight::scene
