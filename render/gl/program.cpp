#include "gl/program.h"

#include <algorithm>
#include <cstdlib>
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

std::string name_log_lines(std::string_view log, const std::vector<std::string>& file_names) {
  // Mesa writes "0:12(7): error: ...", other drivers "ERROR: 0:12: ..."; the number before
  // the colon is the #line source-string number, an index into file_names.
  static const std::regex reference(R"((ERROR: )?(\d+):(\d+)(\(\d+\))?:?)");
  std::string text(log), out;
  auto begin = std::sregex_iterator(text.begin(), text.end(), reference);
  size_t copied = 0;
  for (auto match = begin; match != std::sregex_iterator(); ++match) {
    size_t index = std::stoul((*match)[2].str());
    out += text.substr(copied, size_t(match->position()) - copied);
    out += (index < file_names.size() ? file_names[index] : (*match)[2].str()) + ":" +
           (*match)[3].str() + ":";
    copied = size_t(match->position() + match->length());
  }
  return out + text.substr(copied);
}

ComposedSource compose_shader(std::string_view file_name, std::string_view defines) {
  ComposedSource composed;
  composed.file_names.emplace_back(file_name);
  std::string_view source = shader_source(file_name);
  size_t line_number = 0, start = 0;
  while (start < source.size()) {
    size_t end = source.find('\n', start);
    if (end == std::string_view::npos) end = source.size();
    std::string_view line = source.substr(start, end - start);
    ++line_number;
    constexpr std::string_view directive = "#include \"";
    if (line.starts_with(directive) && line.ends_with("\"")) {
      std::string_view included = line.substr(directive.size(), line.size() - directive.size() - 1);
      int index = int(composed.file_names.size());
      composed.file_names.emplace_back(included);
      composed.text += "#line 1 " + std::to_string(index) + "\n";
      composed.text += std::string(shader_source(included)) + "\n";
      composed.text += "#line " + std::to_string(line_number + 1) + " 0\n";
    } else {
      composed.text += std::string(line) + "\n";
      if (line_number == 1 && !defines.empty()) {  // after #version
        composed.text += std::string(defines) + "\n#line 2 0\n";
      }
    }
    start = end + 1;
  }
  return composed;
}

namespace {

// Fault injection for the tests that prove a technique whose shader does not build falls
// back: HATCHLIGHT_FAULT_SHADER=FILE[,FILE...] makes each FILE fail to compile in the driver.
bool fault_injected(std::string_view file_name) {
  const char* list = std::getenv("HATCHLIGHT_FAULT_SHADER");
  if (list == nullptr) return false;
  std::string_view files(list);
  while (!files.empty()) {
    const size_t comma = std::min(files.find(','), files.size());
    if (files.substr(0, comma) == file_name) return true;
    files.remove_prefix(std::min(comma + 1, files.size()));
  }
  return false;
}

GLuint compile(GLenum stage, std::string_view file_name, std::string_view defines) {
  ComposedSource composed = compose_shader(file_name, defines);
  if (fault_injected(file_name)) {
    composed.text.insert(composed.text.find('\n') + 1,
                         "#error injected by HATCHLIGHT_FAULT_SHADER\n");
  }
  GLuint shader = glCreateShader(stage);
  const char* text = composed.text.data();
  GLint length = static_cast<GLint>(composed.text.size());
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
                    name_log_lines(log, composed.file_names));
}

}  // namespace

Program Program::from_files(std::string_view vertex_file, std::string_view fragment_file,
                            std::string_view defines) {
  GLuint vertex = compile(GL_VERTEX_SHADER, vertex_file, defines);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, fragment_file, defines);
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
void Program::set(const char* name, GLuint value) const { glUniform1ui(location(name), value); }
void Program::set(const char* name, const glm::ivec2& value) const {
  glUniform2iv(location(name), 1, glm::value_ptr(value));
}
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
void Program::set_array(const char* name, const float* values, int count) const {
  glUniform1fv(location(name), count, values);
}
void Program::set_array(const char* name, const GLuint* values, int count) const {
  glUniform1uiv(location(name), count, values);
}

}  // namespace hatchlight::gl
