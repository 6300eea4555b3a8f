#include "control/util/source_error.h"

namespace hatchlight::util {

std::string SourceError::describe() const {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!field.empty()) text += field + ": ";
  return text + message;
}

}  // namespace hatchlight::util
