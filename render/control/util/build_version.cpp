#include "control/util/build_version.h"

#include "build_version_info.h"

namespace hatchlight::util {

std::string_view project_version() { return HATCHLIGHT_PROJECT_VERSION; }

std::string_view git_description() { return HATCHLIGHT_GIT_DESCRIPTION; }

std::string build_version() {
  std::string version(project_version());
  if (!git_description().empty()) version.append("+git.").append(git_description());
  return version;
}

std::string_view build_features() { return HATCHLIGHT_BUILD_FEATURES; }

std::string version_text(std::string_view program) {
  std::string text(program);
  text.append(" ").append(project_version());
  if (!git_description().empty()) text.append(" (git ").append(git_description()).append(")");
  text.append("\nfeatures: ");
  text.append(build_features().empty() ? std::string_view("none") : build_features());
  return text;
}

}  // namespace hatchlight::util
