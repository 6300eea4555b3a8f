#include "scene/scene_controls.h"

#include <stdexcept>
#include <utility>

namespace hatchlight::scene {

control::ChangeSet apply_tokens(control::ControlState& state,
                                const std::vector<std::string>& tokens, const std::string& origin) {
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

LightControls resolve_light_controls(const control::ControlState& state) {
  return {.azimuth_deg = state.number("light.azimuth"),
          .elevation_deg = state.number("light.elevation"),
          .distance_m = state.number("light.distance"),
          .radius_m = state.number("light.radius")};
}

control::ControlState initial_controls(const Scene& scene,
                                       const std::vector<std::string>& set_tokens,
                                       control::ControlState base) {
  control::ControlState state = std::move(base);
  control::Result<control::ChangeSet> from_scene = state.apply(scene.initial_controls);
  if (!from_scene) {
    throw SceneError(scene.source_path + ": controls." + from_scene.error().field + ": " +
                     from_scene.error().message);
  }
  apply_tokens(state, set_tokens, "--set");
  return state;
}

}  // namespace hatchlight::scene
