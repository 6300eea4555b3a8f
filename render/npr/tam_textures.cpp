#include "npr/tam_textures.h"

namespace hatchlight::npr {

TamTextures::TamTextures(const TamUpload& upload) {
  array_ = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D_ARRAY, array_.get());
  level_count_ = int(upload.levels.size());
  const int size = upload.levels.empty() ? 1 : upload.levels[0].size_texels;
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, level_count_, GL_RGBA8, size, size, 2);
  for (int level = 0; level < level_count_; ++level) {
    const TamUpload::Level& texels = upload.levels[std::size_t(level)];
    for (int layer = 0; layer < 2; ++layer) {
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, level, 0, 0, layer, texels.size_texels,
                      texels.size_texels, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                      texels.layers[std::size_t(layer)].data());
    }
  }
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  darkest_ink_ = upload.darkest_ink;
}

}  // namespace hatchlight::npr
