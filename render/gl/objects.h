#pragma once
// Move-only owners of GL object names: each deletes its name exactly once.
#include <utility>

#include "gl/gl.h"

namespace hatchlight::gl {

template <typename Traits>
class Object {
 public:
  Object() = default;
  static Object create() {
    Object object;
    object.name_ = Traits::create();
    return object;
  }
  ~Object() { reset(); }
  Object(Object&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  Object& operator=(Object&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_ != 0) Traits::destroy(name_);
    name_ = 0;
  }

 private:
  GLuint name_ = 0;
};

#define HATCHLIGHT_GL_GEN_TRAITS(TraitsName, gen, del)  \
  struct TraitsName {                                   \
    static GLuint create() {                            \
      GLuint name = 0;                                  \
      gen(1, &name);                                    \
      return name;                                      \
    }                                                   \
    static void destroy(GLuint name) { del(1, &name); } \
  };

HATCHLIGHT_GL_GEN_TRAITS(TextureTraits, glGenTextures, glDeleteTextures)
HATCHLIGHT_GL_GEN_TRAITS(BufferTraits, glGenBuffers, glDeleteBuffers)
HATCHLIGHT_GL_GEN_TRAITS(FramebufferTraits, glGenFramebuffers, glDeleteFramebuffers)
HATCHLIGHT_GL_GEN_TRAITS(RenderbufferTraits, glGenRenderbuffers, glDeleteRenderbuffers)
HATCHLIGHT_GL_GEN_TRAITS(VertexArrayTraits, glGenVertexArrays, glDeleteVertexArrays)
HATCHLIGHT_GL_GEN_TRAITS(SamplerTraits, glGenSamplers, glDeleteSamplers)
HATCHLIGHT_GL_GEN_TRAITS(QueryTraits, glGenQueries, glDeleteQueries)
#undef HATCHLIGHT_GL_GEN_TRAITS

struct ProgramTraits {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint name) { glDeleteProgram(name); }
};

using Texture = Object<TextureTraits>;
using Buffer = Object<BufferTraits>;
using Framebuffer = Object<FramebufferTraits>;
using Renderbuffer = Object<RenderbufferTraits>;
using VertexArray = Object<VertexArrayTraits>;
using Sampler = Object<SamplerTraits>;
using Query = Object<QueryTraits>;
using ProgramName = Object<ProgramTraits>;

}  // namespace hatchlight::gl
