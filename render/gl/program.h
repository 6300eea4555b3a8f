#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "gl/objects.h"

namespace hatchlight::gl {

// A shader failed to compile or link. The message names the shaders/ file and line.
class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A linked program built from two embedded shaders/ files, with uniform setters that
// look locations up by name (programs here have few uniforms; lookups are cheap).
class Program {
 public:
  Program() = default;
  // Throws ShaderError naming the file and line of the first error. `defines` ("#define
  // TAPS 8\n" ...) go after #version in both stages: llvmpipe runs both sides of every
  // branch, so variants are specialised at compile time rather than by uniforms.
  static Program from_files(std::string_view vertex_file, std::string_view fragment_file,
                            std::string_view defines = {});

  GLuint get() const { return program_.get(); }
  void use() const { glUseProgram(program_.get()); }

  void set(const char* name, float value) const;
  void set(const char* name, int value) const;
  void set(const char* name, GLuint value) const;
  void set(const char* name, const glm::ivec2& value) const;
  void set(const char* name, const glm::vec2& value) const;
  void set(const char* name, const glm::vec3& value) const;
  void set(const char* name, const glm::vec4& value) const;
  void set(const char* name, const glm::mat4& value) const;
  void set(const char* name, const glm::mat3& value) const;
  void set(const char* name, const glm::mat2& value) const;
  void set_array(const char* name, const glm::vec2* values, int count) const;
  void set_array(const char* name, const float* values, int count) const;
  void set_array(const char* name, const GLuint* values, int count) const;

 private:
  GLint location(const char* name) const { return glGetUniformLocation(program_.get(), name); }
  ProgramName program_;
};

// Looks an embedded shader up by file name; throws ShaderError when absent.
std::string_view shader_source(std::string_view file_name);

// A shader's text with its `#include "file"` lines (one level) replaced by that embedded
// file between #line directives, so driver messages can name the file the line is in.
struct ComposedSource {
  std::string text;
  std::vector<std::string> file_names;  // [0] the shader itself, then each included file
};
ComposedSource compose_shader(std::string_view file_name, std::string_view defines = {});

// Rewrites a driver info log's "N:LINE(COL)" / "N:LINE:" references as "FILE:LINE", where N
// indexes file_names.
std::string name_log_lines(std::string_view log, const std::vector<std::string>& file_names);

}  // namespace hatchlight::gl
