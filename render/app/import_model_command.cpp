#include "app/import_model_command.h"

#include <cstdint>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "scene/model_import_child.h"

namespace hatchlight::app {
namespace {

struct ImportModelOptions {
  std::string file;
  std::string out;
  std::string hash_hex;
  scene::ModelLimits limits;
};

}  // namespace

void add_import_model_command(CLI::App& app) {
  auto options = std::make_shared<ImportModelOptions>();
  CLI::App* command = app.add_subcommand("import-model", "internal: one model's isolated import");
  command->group("");  // not in --help: the parent spawns it (scene/model_import_child.h)
  command->add_option("--file", options->file)->required();
  command->add_option("--out", options->out)->required();
  command->add_option("--hash", options->hash_hex)->required();
  command->add_option("--max-file-bytes", options->limits.max_file_bytes);
  command->add_option("--max-triangles", options->limits.max_triangles);
  command->add_option("--max-bytes", options->limits.max_bytes);
  command->callback([options] {
    spdlog::set_level(spdlog::level::warn);  // the parent reads the error line from stderr
    const std::uint64_t hash = std::stoull(options->hash_hex, nullptr, 16);
    if (int code =
            scene::run_model_import_child(options->file, options->out, hash, options->limits);
        code != 0) {
      throw CLI::RuntimeError(code);
    }
  });
}

}  // namespace hatchlight::app
