#include "app/reference_command.h"

#include <chrono>
#include <filesystem>
#include <iostream>

#include <spdlog/fmt/fmt.h>

#include "image/image_files.h"
#include "reference/reflection_image.h"
#include "scene/mirror_planes.h"
#include "reference/scene_view_cli.h"
#include "reference/visibility_image.h"

namespace hatchlight::app {
namespace {

struct ReferenceOptions {
  reference::SceneViewOptions view;
  std::string mode = "hard";
  int strata_per_axis = 32;
  std::string out_dir;
};

int run_reference(const ReferenceOptions& options) {
  const reference::SceneView view = reference::open_scene_view(options.view);
  reference::LightSampling sampling;
  sampling.mode = options.mode == "area" ? reference::LightMode::Area : reference::LightMode::Hard;
  sampling.strata_per_axis = options.strata_per_axis;

  const auto start = std::chrono::steady_clock::now();
  const std::vector<float> visibility =
      reference::render_visibility(view.scene, view.camera, view.light, sampling);
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  std::filesystem::create_directories(options.out_dir);
  const std::string path = options.out_dir + "/visibility.pfm";
  image::write_file_atomically(
      path, image::encode_pfm(visibility, view.camera.width_px, view.camera.height_px));
  // One mirror bounce: the visibility seen in the scene's mirrors, as `render --aux reflection`.
  if (!scene::mirror_planes(view.scene, view.scene.camera.eye_m).empty()) {
    image::write_file_atomically(
        options.out_dir + "/reflection.pfm",
        image::encode_pfm(
            reference::reflection_visibility(view.scene, view.camera, view.light, sampling),
            view.camera.width_px, view.camera.height_px));
  }
  const std::string samples =
      sampling.mode == reference::LightMode::Area
          ? fmt::format(" {}x{} samples, radius {} m", sampling.strata_per_axis,
                        sampling.strata_per_axis, view.light.radius_m)
          : "";
  std::cout << fmt::format("reference {} {}x{}{}: {:.0f} ms -> {}\n", options.mode,
                           view.camera.width_px, view.camera.height_px, samples, elapsed_ms, path);
  return 0;
}

}  // namespace

void add_reference_command(CLI::App& app) {
  auto options = std::make_shared<ReferenceOptions>();
  CLI::App* command =
      app.add_subcommand("reference", "exact CPU ray-cast visibility of the view (visibility.pfm)");
  reference::add_scene_view_options(*command, options->view);
  command
      ->add_option("--mode", options->mode,
                   "hard: the light as a point; area: a disc of light.radius")
      ->check(CLI::IsMember({"hard", "area"}))
      ->capture_default_str();
  command
      ->add_option("--samples", options->strata_per_axis,
                   "area mode: N for N×N stratified samples of the disc")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  command->add_option("--out", options->out_dir, "output folder")->required();
  command->callback([options] {
    if (int code = run_reference(*options); code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace hatchlight::app
