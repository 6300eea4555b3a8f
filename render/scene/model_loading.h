#pragma once
// A model file made ready to draw: read from the cache when the cache holds this very file,
// else imported (model_import.h), repaired (mesh_repair.h), given crease normals
// (mesh_normals.h) and hatch coordinates for y up (model_hatch_coordinates.h), and cached.
// Placement (units, axes, strokes per metre; the hatch coordinates made again for z up) comes
// after, per object (model_object.h), so one cached file serves every scene that uses the model.
#include <optional>
#include <string>

#include "control/util/result.h"
#include "scene/model_cache.h"
#include "scene/model_import.h"
#include "scene/model_import_child.h"

namespace hatchlight::scene {

struct ModelLoadOptions {
  ModelLimits limits;
  std::string cache_dir = model_cache_dir();  // empty: no cache
  // Set: a cache miss is imported in a child process (model_import_child.h).
  std::optional<ModelImportIsolation> isolation = model_import_isolation();
};

struct PreparedModel {
  CachedModel model;
  bool from_cache = false;
  double seconds = 0.0;  // reading it: import and preparation, or the cache
};

// The error names no path ("truncated: ...", "nothing to draw: ..."): the caller adds it.
control::Result<PreparedModel, std::string> load_prepared_model(const std::string& path,
                                                                const ModelLoadOptions& options);

// The import and preparation themselves, in this process (the child's part when isolated).
control::Result<CachedModel, std::string> prepare_model_in_process(const std::string& path,
                                                                   const ModelLimits& limits);

// A prepared model's file (a cache file, or the child's result), checked as a cache hit is:
// made from the file with this hash, and the files it refers to unchanged.
control::Result<CachedModel, std::string> read_prepared_model_file(const std::string& file,
                                                                   std::uint64_t model_hash,
                                                                   const ModelLimits& limits);

}  // namespace hatchlight::scene
