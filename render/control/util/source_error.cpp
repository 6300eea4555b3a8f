#include "control/util/source_error.h"

#include <fstream>
#include <sstream>

namespace hatchlight::util {

std::string SourceError::describe() const {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!field.empty()) text += field + ": ";
  return text + message;
}

control::Result<std::string, SourceError> read_source_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return SourceError{path, 0, "", "cannot open"};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace hatchlight::util
