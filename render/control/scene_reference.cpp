#include "control/scene_reference.h"

#include <algorithm>
#include <string>

namespace hatchlight::control {

namespace {

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

Error scene_error(std::string message) {
  return Error{std::string(kSceneField), std::move(message)};
}

std::optional<Error> check_length(std::string_view reference) {
  if (reference.empty()) return scene_error("expected a scene name or path, got nothing");
  if (reference.size() > kMaxSceneReferenceBytes) {
    return scene_error(std::to_string(reference.size()) + " bytes; at most " +
                       std::to_string(kMaxSceneReferenceBytes));
  }
  return std::nullopt;
}

}  // namespace

bool is_scene_path(std::string_view reference) {
  return reference.ends_with(".toml") || reference.starts_with('/') || reference.starts_with('.');
}

std::optional<Error> check_scene_reference(std::string_view reference) {
  if (std::optional<Error> error = check_length(reference)) return error;
  return is_scene_path(reference) ? std::nullopt : check_scene_name(reference);
}

std::optional<Error> check_scene_name(std::string_view name) {
  if (std::optional<Error> error = check_length(name)) return error;
  if (is_scene_path(name)) {
    return scene_error("'" + std::string(name.substr(0, 64)) +
                       "' is a path; only a scene name (under config/scenes/) is accepted here");
  }
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string_view level = name.substr(start, end - start);
    if (level.empty() || level == "." || level == ".." ||
        !std::all_of(level.begin(), level.end(), name_char)) {
      return scene_error("'" + std::string(name.substr(0, 64)) +
                         "': a scene name is levels of A-Z a-z 0-9 . _ - joined by '/' "
                         "(no empty, '.' or '..' level)");
    }
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace hatchlight::control
