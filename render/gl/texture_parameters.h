#pragma once
// The sampling every non-repeating texture here uses: one filter both ways, clamped edges.
#include "gl/gl.h"
#include "gl/objects.h"

namespace hatchlight::gl {

// On the texture bound to GL_TEXTURE_2D.
inline void set_clamped_filter(GLenum filter) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

// One level of `format`, `width_px` × `height_px`, with that sampling; left unbound.
inline Texture clamped_texture(GLenum format, int width_px, int height_px, GLenum filter) {
  Texture texture = Texture::create();
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glTexStorage2D(GL_TEXTURE_2D, 1, format, width_px, height_px);
  set_clamped_filter(filter);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

}  // namespace hatchlight::gl
