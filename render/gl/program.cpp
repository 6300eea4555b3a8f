#include "gl/program.h"

#include <regex>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "gl/embedded_shaders.h"

namespace hatchlight::gl {

std::string_view shader_source(std::string_view file_name) {
  for (const EmbeddedShader& shader : embedded_shaders()) {
    if (shader.file_name == file_name) return shader.source;
  }
  throw ShaderError("shader " + std::string(file_name) + ": not embedded in this build");
}

std::string name_log_lines(std::string_view log, std::string_view file_name) {
  // Mesa writes "0:12(7): error: ...", other drivers "ERROR: 0:12: ...".
  static const std::regex reference(R"((ERROR: )?0:(\d+)(\(\d+\))?:?)");
  return std::regex_replace(std::string(log), reference, std::string(file_name) + ":$2:");
}

namespace {

GLuint compile(GLenum stage, std::string_view file_name) {
  std::string_view source = shader_source(file_name);
  GLuint shader = glCreateShader(stage);
  const char* text = source.data();
  GLint length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint log_length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &log_length);
  std::string log(static_cast<size_t>(std::max(log_length, 1)), '\0');
  glGetShaderInfoLog(shader, log_length, nullptr, log.data());
  glDeleteShader(shader);
  throw ShaderError("shader " + std::string(file_name) + " failed to compile:\n" +
                    name_log_lines(log, file_name));
}

}  // namespace

Program Program::from_files(std::string_view vertex_file, std::string_view fragment_file) {
  GLuint vertex = compile(GL_VERTEX_SHADER, vertex_file);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, fragment_file);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  Program program;
  program.program_ = ProgramName::create();
  GLuint name = program.program_.get();
  glAttachShader(name, vertex);
  glAttachShader(name, fragment);
  glLinkProgram(name);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(name, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint log_length = 0;
    glGetProgramiv(name, GL_INFO_LOG_LENGTH, &log_length);
    std::string log(static_cast<size_t>(std::max(log_length, 1)), '\0');
    glGetProgramInfoLog(name, log_length, nullptr, log.data());
    throw ShaderError("program " + std::string(vertex_file) + " + " + std::string(fragment_file) +
                      " failed to link:\n" + log);
  }
  return program;
}

void Program::set(const char* name, float value) const { glUniform1f(location(name), value); }
void Program::set(const char* name, int value) const { glUniform1i(location(name), value); }
void Program::set(const char* name, const glm::vec2& value) const {
  glUniform2fv(location(name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::vec3& value) const {
  glUniform3fv(location(name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::vec4& value) const {
  glUniform4fv(location(name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::mat4& value) const {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::mat3& value) const {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::mat2& value) const {
  glUniformMatrix2fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set_array(const char* name, const glm::vec2* values, int count) const {
  glUniform2fv(location(name), count, glm::value_ptr(values[0]));
}

}  // namespace hatchlight::gl
