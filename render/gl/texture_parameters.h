#pragma once
// The sampling every non-repeating texture here uses: one filter both ways, clamped edges.
#include "gl/gl.h"

namespace hatchlight::gl {

// On the texture bound to GL_TEXTURE_2D.
inline void set_clamped_filter(GLenum filter) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace hatchlight::gl
