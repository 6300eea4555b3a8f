#include "npr/tam_upload.h"

#include <stdexcept>

namespace hatchlight::npr {
namespace {

// Interleaves four tone images (tone -1 = bare paper, zero ink) into RGBA texels.
std::vector<std::uint8_t> interleave(const TonalArtMap& map, int level, const int (&tones)[4]) {
  const int size = map.levels[std::size_t(level)].size_texels;
  std::vector<std::uint8_t> texels(std::size_t(size) * std::size_t(size) * 4, 0);
  for (int channel = 0; channel < 4; ++channel) {
    if (tones[channel] < 0) continue;
    std::span<const std::uint8_t> image = map.tone_image(level, tones[channel]);
    for (std::size_t i = 0; i < image.size(); ++i) texels[i * 4 + std::size_t(channel)] = image[i];
  }
  return texels;
}

}  // namespace

TamUpload tam_upload(const TonalArtMap& map) {
  if (map.tone_count() != kTamUploadTones) {
    throw std::invalid_argument("tam_upload: the hatching shader blends exactly 6 tones");
  }
  constexpr int kLayerTones[2][4] = {{0, 1, 2, 3}, {3, 4, 5, -1}};
  TamUpload upload;
  upload.darkest_ink = map.tone_target_ink[0];
  for (int level = 0; level < map.level_count(); ++level) {
    TamUpload::Level& out = upload.levels.emplace_back();
    out.size_texels = map.levels[std::size_t(level)].size_texels;
    for (int layer = 0; layer < 2; ++layer) {
      out.layers[std::size_t(layer)] = interleave(map, level, kLayerTones[layer]);
    }
  }
  return upload;
}

}  // namespace hatchlight::npr
