#include "app/export_command.h"

#include <filesystem>
#include <iostream>
#include <span>

#include "image/image_files.h"
#include "reference/scene_export.h"
#include "reference/scene_view_cli.h"

namespace hatchlight::app {
namespace {

struct ExportOptions {
  reference::SceneViewOptions view;
  std::string out_dir;
};

void write_text(const std::string& path, const std::string& text) {
  image::write_file_atomically(path, text);
  std::cout << path << "\n";
}

int run_export(const ExportOptions& options) {
  const reference::SceneView view = reference::open_scene_view(options.view);
  std::filesystem::create_directories(options.out_dir);
  write_text(options.out_dir + "/scene.obj", reference::encode_scene_obj(view.scene));
  write_text(options.out_dir + "/view.json", reference::encode_view_json(view));
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command =
      app.add_subcommand("export", "the view for outside tools: scene.obj and view.json");
  reference::add_scene_view_options(*command, options->view);
  command->add_option("--out", options->out_dir, "output folder")->required();
  command->callback([options] {
    if (int code = run_export(*options); code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace hatchlight::app
