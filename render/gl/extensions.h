#pragma once
// Extension lists as GL and EGL report them: one space-separated string. Pure string work, so
// gl/ and platform/ (EGL) share it without either including the other.
#include <string_view>

namespace hatchlight::gl {

// Whether `extension` is a whole word of `extension_list` (null: none).
bool has_extension(const char* extension_list, std::string_view extension);

}  // namespace hatchlight::gl
