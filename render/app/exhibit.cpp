#include "app/exhibit.h"

#include <stdexcept>

#include <spdlog/spdlog.h>

#include "npr/tonal_art_map.h"
#include "scene/scene.h"

namespace hatchlight::app {

control::ChangeSet apply_assignments(control::ControlState& state,
                                     const std::vector<std::string>& tokens,
                                     const std::string& origin) {
  control::Update update;
  for (const std::string& token : tokens) {
    control::Result<control::Assignment> assignment = control::parse_assignment(token);
    if (!assignment) {
      throw std::runtime_error(origin + ": " + assignment.error().field + ": " +
                               assignment.error().message);
    }
    update.push_back(assignment.value());
  }
  control::Result<control::ChangeSet> changes = state.apply(update);
  if (!changes) {
    throw std::runtime_error(origin + ": " + changes.error().field + ": " +
                             changes.error().message);
  }
  return changes.value();
}

Exhibit open_exhibit(const ExhibitOptions& options) {
  Exhibit exhibit;
  scene::Scene scene = scene::load_scene_file(scene::resolve_scene_path(options.scene));
  control::Result<control::ChangeSet> initial = exhibit.controls.apply(scene.initial_controls);
  if (!initial) {
    throw std::runtime_error(scene.source_path + ": controls." + initial.error().field + ": " +
                             initial.error().message);
  }
  std::vector<std::string> overrides = options.set;
  if (!options.technique.empty()) overrides.push_back("technique=" + options.technique);
  apply_assignments(exhibit.controls, overrides, "--set");

  exhibit.display = platform::open_platform(options.platform, options.size);
  spdlog::info("{}: {} ({}), {}x{}", exhibit.display->name(),
               reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
               reinterpret_cast<const char*>(glGetString(GL_VERSION)),
               exhibit.display->width_px(), exhibit.display->height_px());
  npr::TonalArtMap tonal_art_map = npr::generate_tonal_art_map(npr::TonalArtMapParams{});
  exhibit.renderer = std::make_unique<frame::Renderer>(
      std::move(scene), exhibit.display->width_px(), exhibit.display->height_px(), npr::Style{},
      tonal_art_map);
  return exhibit;
}

}  // namespace hatchlight::app
