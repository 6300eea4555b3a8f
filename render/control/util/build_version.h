#pragma once
// What this build is, for both programs' --version, `ctl status` and the room's status: a
// technician comparing a room of kiosks sees which build and which features each one runs.
#include <string>
#include <string_view>

namespace hatchlight::util {

// The project's version from CMake ("0.1.0") and, built from a checkout, `git describe`'s
// ("b08a148-dirty"; empty from a source tarball).
std::string_view project_version();
std::string_view git_description();
// One token for status lines: "0.1.0+git.b08a148-dirty", or "0.1.0".
std::string build_version();
// The optional features built in, space-separated: "kms gpio hid hotplug camera ...".
std::string_view build_features();
// `PROGRAM --version`'s text: "PROGRAM 0.1.0 (git b08a148)\nfeatures: kms gpio ...".
std::string version_text(std::string_view program);

}  // namespace hatchlight::util
