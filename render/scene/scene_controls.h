#pragma once
// The control state a scene starts with: the vocabulary's defaults, then the scene file's
// [controls], then command-line `--set K=V` tokens. Shared by every command that opens a
// scene (render, run, reference, export), so they all see the same state.
#include <string>
#include <vector>

#include "control/control_state.h"
#include "scene/scene.h"

namespace hatchlight::scene {

// Parses and applies "K=V" tokens all or nothing; throws std::runtime_error
// "ORIGIN: FIELD: message" naming the bad token or key.
control::ChangeSet apply_tokens(control::ControlState& state,
                                const std::vector<std::string>& tokens, const std::string& origin);

// From `base` (the defaults, or a state already held to the styles loaded:
// ControlState::limit_choices). Throws SceneError or std::runtime_error naming the file, key
// or token.
control::ControlState initial_controls(const Scene& scene,
                                       const std::vector<std::string>& set_tokens,
                                       control::ControlState base = {});

// The light.* controls of `state`, typed. The frame's resolver (frame/frame_settings.h) and
// the reference, which is pure CPU, both read the light through this.
LightControls resolve_light_controls(const control::ControlState& state);

}  // namespace hatchlight::scene
