#include "shadows/light_cube_depth_map.h"

#include "shadows/light_depth_map.h"

namespace hatchlight::shadows {

LightCubeDepthMap::LightCubeDepthMap() = default;

void LightCubeDepthMap::ensure_size(int size_texels) {
  if (size_texels == size_texels_) return;
  cube_texture_ = gl::Texture::create();
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube_texture_.get());
  glTexStorage2D(GL_TEXTURE_CUBE_MAP, 1, GL_DEPTH_COMPONENT24, size_texels, size_texels);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  framebuffer_ = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  GLenum none = GL_NONE;
  glDrawBuffers(1, &none);
  glReadBuffer(GL_NONE);
  size_texels_ = size_texels;
}

void LightCubeDepthMap::render(const view::FrameView& view, const CubeFrustum& cube,
                               int size_texels) {
  ensure_size(size_texels);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  for (int face = 0; face < 6; ++face) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                           GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), cube_texture_.get(), 0);
    draw_caster_depth(depth_programs_, view, cube.face_view_projection[size_t(face)], size_texels_);
  }
}

}  // namespace hatchlight::shadows
