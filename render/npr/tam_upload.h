#pragma once
// A tonal art map as the GPU takes it (tam_textures.h): per mip level, its six tones interleaved
// into two RGBA layers whose channels overlap by one tone (layer 0: tones 0,1,2,3; layer 1:
// tones 3,4,5, paper). Made on the CPU, on a scene load's worker thread, so the frame loop only
// copies bytes to the driver (a 1024-texel map is 11 MB; interleaving it on the loop held a
// scene switch for half a second under AddressSanitizer).
#include <array>
#include <cstdint>
#include <vector>

#include "npr/tonal_art_map.h"

namespace hatchlight::npr {

struct TamUpload {
  struct Level {
    int size_texels = 0;
    std::array<std::vector<std::uint8_t>, 2> layers;  // RGBA8, row-major
  };
  std::vector<Level> levels;  // [0] finest
  float darkest_ink = 1.0f;   // tone 0's target coverage
};

inline constexpr int kTamUploadTones = 6;  // what the layers' channels hold

// `map.tone_count()` must be kTamUploadTones.
TamUpload tam_upload(const TonalArtMap& map);

}  // namespace hatchlight::npr
