#pragma once
// Reading a framebuffer's colour back to the CPU.
#include <cstddef>
#include <vector>

#include "gl/gl.h"

namespace hatchlight::gl {

// All four channels of `framebuffer`'s colour (rows bottom to top; RGBA is what GLES 3.0
// guarantees to read, also of integer targets), once everything drawn has finished. The
// finish is for llvmpipe, which makes a readback wait only for what the bound draw
// framebuffer writes: a texture written through another one (the volume technique draws the
// visibility through its own, with its own depth-stencil) could be read half-rasterized.
// Measured: 4 of 21 runs of test_hard_cases under load read stale visibility, 0 of 21 with
// the finish. A readback waits for the GPU anyway.
template <typename Texel>
std::vector<Texel> read_rgba(GLuint framebuffer, int width_px, int height_px, GLenum format,
                             GLenum type) {
  std::vector<Texel> texels(std::size_t(width_px) * std::size_t(height_px) * 4);
  glFinish();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glReadPixels(0, 0, width_px, height_px, format, type, texels.data());
  return texels;
}

}  // namespace hatchlight::gl
