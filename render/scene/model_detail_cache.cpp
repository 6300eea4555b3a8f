#include "scene/model_detail_cache.h"

#include <bit>
#include <filesystem>
#include <string_view>

#include <spdlog/spdlog.h>

#include "control/util/input_file.h"
#include "image/image_files.h"
#include "scene/content_hash.h"
#include "scene/model_cache.h"

namespace hatchlight::scene {
namespace {

// Bump when model_detail.cpp's rule or mesh_simplify's results change.
constexpr std::uint64_t kFitRevision = 2;  // 2: simplified over welded positions, charts remade
// A fitted mesh is at most the scene totals' 2^20 triangles, each corner its own vertex.
constexpr std::size_t kMaxFittedFileBytes = std::size_t(160) << 20;

std::uint64_t caster_key(std::uint64_t key) { return content_hash("caster", key); }

std::optional<Mesh> read_one(const std::string& file, std::uint64_t key) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) return std::nullopt;
  auto bytes = util::read_input_file(file, kMaxFittedFileBytes, "a fitted model cache file");
  if (!bytes) {
    spdlog::warn("ignoring {}: {}", file, bytes.error().describe());
    return std::nullopt;
  }
  auto cached = decode_cached_model(bytes.value(), key);
  if (!cached) {
    spdlog::warn("ignoring fitted model cache file {}: {}; fitting the model again", file,
                 cached.error());
    return std::nullopt;
  }
  return std::move(cached.value().mesh);
}

void write_one(const std::string& file, std::uint64_t key, const Mesh& mesh) {
  CachedModel model;
  model.mesh = mesh;
  model.sources.push_back({"fitted", 0, key});
  image::write_file_atomically(file, encode_cached_model(model));
}

}  // namespace

std::uint64_t fitted_meshes_key(const Mesh& placed, std::uint64_t drawn_triangles,
                                double drawn_error, double caster_error) {
  std::uint64_t key =
      content_hash(std::string_view(reinterpret_cast<const char*>(placed.vertices.data()),
                                    placed.vertices.size() * sizeof(Vertex)),
                   kFitRevision);
  key = content_hash(std::string_view(reinterpret_cast<const char*>(placed.indices.data()),
                                      placed.indices.size() * sizeof(std::uint32_t)),
                     key);
  for (std::uint64_t value : {drawn_triangles, std::bit_cast<std::uint64_t>(drawn_error),
                              std::bit_cast<std::uint64_t>(caster_error)}) {
    key = content_hash(std::string_view(reinterpret_cast<const char*>(&value), sizeof(value)), key);
  }
  return key;
}

std::optional<FittedMeshes> read_fitted_meshes(const std::string& cache_dir, std::uint64_t key) {
  if (cache_dir.empty()) return std::nullopt;
  std::optional<Mesh> drawn = read_one(model_cache_path(cache_dir, key), key);
  if (!drawn) return std::nullopt;
  std::optional<Mesh> caster =
      read_one(model_cache_path(cache_dir, caster_key(key)), caster_key(key));
  if (!caster) return std::nullopt;
  return FittedMeshes{std::move(*drawn), std::move(*caster)};
}

void write_fitted_meshes(const std::string& cache_dir, std::uint64_t key,
                         const FittedMeshes& meshes) {
  if (cache_dir.empty()) return;
  const std::string drawn_file = model_cache_path(cache_dir, key);
  try {
    std::filesystem::create_directories(std::filesystem::path(drawn_file).parent_path());
    // The caster first: a drawn file is only found beside its caster.
    write_one(model_cache_path(cache_dir, caster_key(key)), caster_key(key), meshes.caster);
    write_one(drawn_file, key, meshes.drawn);
  } catch (const std::exception& error) {
    // The model is still shown; the next load fits it again.
    spdlog::warn("could not cache a fitted model as {}: {}", drawn_file, error.what());
  }
}

}  // namespace hatchlight::scene
