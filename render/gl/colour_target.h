#pragma once
// A texture with a framebuffer drawing into it: the intermediate images of post passes
// (outline edges, glow mask and blur).
#include <stdexcept>
#include <string>

#include <spdlog/fmt/fmt.h>

#include "gl/objects.h"
#include "gl/texture_parameters.h"

namespace hatchlight::gl {

struct ColourTarget {
  Texture texture;
  Framebuffer framebuffer;

  // One level of `format`, clamped at the edges; throws std::runtime_error naming `what`
  // when the framebuffer is incomplete.
  static ColourTarget create(GLenum format, int width_px, int height_px, GLenum filter,
                             const char* what) {
    ColourTarget target{clamped_texture(format, width_px, height_px, filter),
                        Framebuffer::create()};
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                           target.texture.get(), 0);
    if (GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error(fmt::format("{} framebuffer incomplete: {:#x}", what, status));
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return target;
  }
};

}  // namespace hatchlight::gl
