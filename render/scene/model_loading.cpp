#include "scene/model_loading.h"

#include <chrono>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "control/util/input_file.h"
#include "image/image_files.h"
#include "scene/content_hash.h"
#include "scene/mesh_normals.h"
#include "scene/model_hatch_coordinates.h"
#include "scene/mesh_repair.h"

namespace hatchlight::scene {
namespace {

// A cache file holds 32 bytes a vertex and 12 a triangle: the largest model the limits allow
// (2^22 triangles, each corner its own vertex) is about 450 MB.
constexpr std::size_t kMaxCacheFileBytes = std::size_t(512) << 20;

// The cached model, if the cache holds one made from these very files.
std::optional<CachedModel> read_cache(const std::string& cache_file, std::uint64_t model_hash,
                                      const ModelLimits& limits) {
  std::error_code error;
  if (!std::filesystem::exists(cache_file, error)) return std::nullopt;
  auto cached = read_prepared_model_file(cache_file, model_hash, limits);
  if (!cached) {
    spdlog::warn("ignoring model cache file {}: {}; preparing the model again", cache_file,
                 cached.error());
    return std::nullopt;
  }
  return std::move(cached).value();
}

void write_cache(const std::string& cache_file, const CachedModel& model) {
  try {
    std::filesystem::create_directories(std::filesystem::path(cache_file).parent_path());
    image::write_file_atomically(cache_file, encode_cached_model(model));
  } catch (const std::exception& error) {
    // The model is still shown; the next start prepares it again.
    spdlog::warn("could not cache a prepared model as {}: {}", cache_file, error.what());
  }
}

}  // namespace

control::Result<CachedModel, std::string> read_prepared_model_file(const std::string& file,
                                                                   std::uint64_t model_hash,
                                                                   const ModelLimits& limits) {
  auto bytes = util::read_input_file(file, kMaxCacheFileBytes, "a model cache file");
  if (!bytes) return bytes.error().describe();
  auto cached = decode_cached_model(bytes.value(), model_hash);
  if (!cached) return cached.error();
  // The files it refers to (a glTF's buffers) must be as they were too.
  for (std::size_t i = 1; i < cached.value().sources.size(); ++i) {
    const ImportedSource& source = cached.value().sources[i];
    auto source_bytes = util::read_input_file(source.path, limits.max_file_bytes, "a model part");
    if (!source_bytes || content_hash(source_bytes.value()) != source.content_hash) {
      return source.path + " has changed";
    }
  }
  return cached;
}

control::Result<CachedModel, std::string> prepare_model_in_process(const std::string& path,
                                                                   const ModelLimits& limits) {
  auto imported = import_model_file(path, limits);
  if (!imported) return imported.error();
  auto repaired = repair_mesh(imported.value());
  if (!repaired) return repaired.error();
  CachedModel model;
  model.sources = std::move(imported.value().sources);
  imported = ImportedModel();
  model.repair = repaired.value().report;
  model.mesh =
      smooth_normals(repaired.value().positions, repaired.value().indices, kDefaultCreaseAngleDeg);
  // The dearest step (about 60 ms per 10^5 triangles), so cached: y up, a stroke per file unit.
  // Charts do not depend on scale, so placement only scales them (model_object.cpp).
  assign_hatch_coordinates(model.mesh, 1.0f, {0.0f, 1.0f, 0.0f});
  return model;
}

control::Result<PreparedModel, std::string> load_prepared_model(const std::string& path,
                                                                const ModelLoadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto bytes = util::read_input_file(path, options.limits.max_file_bytes, "a model");
  if (!bytes) return bytes.error().message;
  const std::uint64_t model_hash = content_hash(bytes.value());
  bytes = std::string();  // the import reads it again, through its own file system
  const std::string cache_file =
      options.cache_dir.empty() ? std::string() : model_cache_path(options.cache_dir, model_hash);
  if (!cache_file.empty()) {
    if (std::optional<CachedModel> cached = read_cache(cache_file, model_hash, options.limits)) {
      return PreparedModel{std::move(*cached), true, seconds()};
    }
  }
  if (options.isolation) {
    auto isolated =
        prepare_model_isolated(path, cache_file, model_hash, options.limits, *options.isolation);
    if (!isolated) return isolated.error();
    return PreparedModel{std::move(isolated).value(), false, seconds()};
  }
  auto model = prepare_model_in_process(path, options.limits);
  if (!model) return model.error();
  PreparedModel prepared;
  prepared.model = std::move(model).value();
  if (prepared.model.sources.empty() || prepared.model.sources.front().content_hash != model_hash) {
    // The file changed between the two reads: do not cache what may be a mix.
    prepared.model.sources.insert(prepared.model.sources.begin(), {path, 0, ~model_hash});
  } else if (!cache_file.empty()) {
    write_cache(cache_file, prepared.model);
  }
  prepared.seconds = seconds();
  return prepared;
}

}  // namespace hatchlight::scene
