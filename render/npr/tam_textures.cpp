#include "npr/tam_textures.h"

#include <stdexcept>
#include <vector>

namespace hatchlight::npr {
namespace {

// Interleaves four tone images (tone -1 = bare paper, zero ink) into RGBA texels.
std::vector<uint8_t> interleave(const TonalArtMap& map, int level, const int (&tones)[4]) {
  const int size = map.levels[size_t(level)].size_texels;
  std::vector<uint8_t> texels(size_t(size) * size_t(size) * 4, 0);
  for (int channel = 0; channel < 4; ++channel) {
    if (tones[channel] < 0) continue;
    std::span<const uint8_t> image = map.tone_image(level, tones[channel]);
    for (size_t i = 0; i < image.size(); ++i) texels[i * 4 + size_t(channel)] = image[i];
  }
  return texels;
}

}  // namespace

TamTextures::TamTextures(const TonalArtMap& map) {
  if (map.tone_count() != kToneCount) {
    throw std::invalid_argument("TamTextures: the hatching shader blends exactly 6 tones");
  }
  constexpr int kLayerTones[2][4] = {{0, 1, 2, 3}, {3, 4, 5, -1}};
  array_ = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D_ARRAY, array_.get());
  const int levels = map.level_count();
  level_count_ = levels;
  const int size = map.levels[0].size_texels;
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, levels, GL_RGBA8, size, size, 2);
  for (int level = 0; level < levels; ++level) {
    const int level_size = map.levels[size_t(level)].size_texels;
    for (int layer = 0; layer < 2; ++layer) {
      std::vector<uint8_t> texels = interleave(map, level, kLayerTones[layer]);
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, level, 0, 0, layer, level_size, level_size, 1, GL_RGBA,
                      GL_UNSIGNED_BYTE, texels.data());
    }
  }
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  darkest_ink_ = map.tone_target_ink[0];
}

}  // namespace hatchlight::npr
