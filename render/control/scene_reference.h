#pragma once
// `scene=NAME|PATH` in a `set`: which scene the kiosk shows. It is not a control value (the
// vocabulary's keys are the state of one scene, and a new scene brings its own [controls]), so
// it travels beside a set's assignments (`Request::scene`) and is checked here, in the contract,
// by every side that sends or receives it: the socket, `hatchlight ctl`, the room.
//
// A name is looked up as config/scenes/NAME.toml (it may name a subfolder: "hard/thin_caster");
// a path ends in .toml or starts with '/' or '.' and is read as given.
#include <cstddef>
#include <optional>
#include <string_view>

#include "control/util/result.h"

namespace hatchlight::control {

inline constexpr std::string_view kSceneField = "scene";
// Longest scene name or path in a request: PATH_MAX would not fit a request line with other
// pairs; a longer one is refused naming `scene`.
inline constexpr std::size_t kMaxSceneReferenceBytes = 1024;

// The rule resolve_scene_path() (scene/) follows: true for a path, false for a name.
bool is_scene_path(std::string_view reference);

// A name or a path as the control socket accepts it (its peers are trusted users): not empty,
// at most kMaxSceneReferenceBytes, and a name is a valid name (below). Errors name `scene`.
std::optional<Error> check_scene_reference(std::string_view reference);

// A name only, as the room accepts it: 1..kMaxSceneReferenceBytes of [A-Za-z0-9._-] levels
// joined by '/', no level that is empty, "." or "..", so it stays under config/scenes/.
std::optional<Error> check_scene_name(std::string_view name);

}  // namespace hatchlight::control
