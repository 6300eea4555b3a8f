#pragma once
// A prepared model (repaired, with normals and hatch coordinates) as a cache file, so a kiosk's
// second start of a scene reads it instead of importing and repairing again. Found by the model
// file's content hash; never trusted blindly: a header with a format version, the counts and the
// hashes of the files it was made from, and a checksum over the whole; anything that does not match
// is ignored (and rebuilt by the caller). Pure: bytes in, bytes out (model_loading.h does the I/O).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "control/util/result.h"
#include "scene/mesh.h"
#include "scene/mesh_repair.h"
#include "scene/model_import.h"

namespace hatchlight::scene {

struct CachedModel {
  // The file's units and axes; normals; hatch coordinates for y up at one stroke per file unit
  // (split on their seams).
  Mesh mesh;
  RepairReport repair;
  std::vector<ImportedSource> sources;  // the model file first
};

// CACHE_DIR/models/HASH.mesh
std::string model_cache_path(const std::string& cache_dir, std::uint64_t model_hash);

// Where prepared models are cached: $HATCHLIGHT_CACHE_DIR, else systemd's $CACHE_DIRECTORY
// (the unit's CacheDirectory=hatchlight: /var/cache/hatchlight), else $XDG_CACHE_HOME/hatchlight,
// else ~/.cache/hatchlight; empty (no cache) when none is set. HATCHLIGHT_CACHE_DIR="" or
// "off" turns the cache off.
std::string model_cache_dir();

std::string encode_cached_model(const CachedModel& model);
// The model, or why these bytes are not a cache of a file with this hash for this build.
control::Result<CachedModel, std::string> decode_cached_model(std::string_view bytes,
                                                              std::uint64_t model_hash);

}  // namespace hatchlight::scene
