// This build has no import library (assimp was not found at configure time).
#include "scene/model_import.h"

namespace hatchlight::scene {

bool model_import_available() { return false; }

control::Result<ImportedModel, std::string> import_model_file(const std::string&,
                                                              const ModelLimits&) {
  return std::string(
      "this build reads no model files (it was built without assimp: Debian libassimp-dev)");
}

}  // namespace hatchlight::scene
