#pragma once
// A model's fitted meshes (model_detail.h: drawn and shadow caster) in the model cache, so a
// kiosk's next start of the same scene at the same screen size reads them instead of
// simplifying again (1.6 million triangles: about 2 s and 140 MB of the simplifier's working
// memory). Keyed by the placed mesh's bytes (so its placement and hatch coordinates are in the
// key), the detail target and this rule's revision; two files in the model cache's format
// (model_cache.h), checked as a model cache file is: anything that does not match is ignored
// and made again.
#include <cstdint>
#include <optional>
#include <string>

#include "scene/mesh.h"

namespace hatchlight::scene {

struct FittedMeshes {
  Mesh drawn;
  Mesh caster;
};

// The key of `placed` simplified to `drawn_triangles` within `drawn_error` with a caster
// within `caster_error` (both in the mesh's units).
std::uint64_t fitted_meshes_key(const Mesh& placed, std::uint64_t drawn_triangles,
                                double drawn_error, double caster_error);

// Empty `cache_dir`: no cache (nothing read, nothing written).
std::optional<FittedMeshes> read_fitted_meshes(const std::string& cache_dir, std::uint64_t key);
void write_fitted_meshes(const std::string& cache_dir, std::uint64_t key,
                         const FittedMeshes& meshes);

}  // namespace hatchlight::scene
