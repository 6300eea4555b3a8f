#include "gl/extensions.h"

namespace hatchlight::gl {

bool has_extension(const char* extension_list, std::string_view extension) {
  if (extension_list == nullptr) return false;
  std::string_view list(extension_list);
  size_t start = 0;
  while (start < list.size()) {
    size_t end = list.find(' ', start);
    if (end == std::string_view::npos) end = list.size();
    if (list.substr(start, end - start) == extension) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace hatchlight::gl
