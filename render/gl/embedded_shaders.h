#pragma once
#include <string_view>
#include <vector>

namespace hatchlight::gl {

// A GLSL source from shaders/, embedded at build time under its file name.
struct EmbeddedShader {
  std::string_view file_name;
  std::string_view source;
};

const std::vector<EmbeddedShader>& embedded_shaders();

}  // namespace hatchlight::gl
