#include "app/prepare_command.h"

#include <cstdlib>
#include <iostream>
#include <memory>

#include <spdlog/fmt/fmt.h>

#include "scene/model_cache.h"
#include "scene/scene.h"
#include "scene/scene_totals.h"

namespace hatchlight::app {
namespace {

struct PrepareOptions {
  std::string scene;
  std::string cache_dir;
};

int run_prepare(const PrepareOptions& options) {
  if (!options.cache_dir.empty()) ::setenv("HATCHLIGHT_CACHE_DIR", options.cache_dir.c_str(), 1);
  const std::string cache_dir = scene::model_cache_dir();
  if (cache_dir.empty()) {
    throw std::runtime_error(
        "prepare: no cache directory: give --cache-dir, or set HATCHLIGHT_CACHE_DIR, "
        "XDG_CACHE_HOME or HOME");
  }
  const scene::Scene loaded = scene::load_scene_file(scene::resolve_scene_path(options.scene));
  std::size_t models = 0;
  for (std::size_t i = 0; i < loaded.objects.size(); ++i) {
    const scene::SceneObject& object = loaded.objects[i];
    if (!object.imported) continue;
    ++models;
    const scene::ModelSummary& model = *object.imported;
    std::cout << fmt::format(
        "object[{}] {}: {}: {}; {} triangles; {} in {:.0f} ms\n", i, object.name, model.path,
        scene::describe_repair(model.repair), scene::count_text(object.mesh.indices.size() / 3),
        model.from_cache ? "already cached, read" : "prepared and cached", model.prepare_s * 1e3);
  }
  std::cout << fmt::format("{} model{} of {} prepared; cache: {}/models\n", models,
                           models == 1 ? "" : "s", loaded.source_path, cache_dir);
  return 0;
}

}  // namespace

void add_prepare_command(CLI::App& app) {
  auto options = std::make_shared<PrepareOptions>();
  CLI::App* command = app.add_subcommand(
      "prepare", "import, repair and cache every model file of a scene ahead of time");
  command->add_option("--scene", options->scene, "scene name or file")->required();
  command->add_option("--cache-dir", options->cache_dir,
                      "cache folder (default: $HATCHLIGHT_CACHE_DIR, systemd's $CACHE_DIRECTORY, "
                      "$XDG_CACHE_HOME/hatchlight or ~/.cache/hatchlight)");
  command->callback([options] {
    if (int code = run_prepare(*options); code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace hatchlight::app
