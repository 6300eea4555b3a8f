#pragma once
// The tonal art map on the GPU: six tones in a two-layer RGBA8 array texture whose channels
// overlap by one tone (layer 0: tones 0,1,2,3; layer 1: tones 3,4,5, paper), so the two
// adjacent tones a pixel blends are always in one layer — one trilinear fetch per hatch
// layer, the layer picked by coordinate, not by a branch. Every mip level is uploaded from
// the generator's own images, never glGenerateMipmap, so strokes keep their width in texels.
#include "gl/objects.h"
#include "npr/tonal_art_map.h"

namespace hatchlight::npr {

class TamTextures {
 public:
  static constexpr int kToneCount = 6;
  explicit TamTextures(const TonalArtMap& map);  // map.tone_count() must be kToneCount

  GLuint array_texture() const { return array_.get(); }
  float darkest_ink() const { return darkest_ink_; }
  int level_count() const { return level_count_; }

 private:
  gl::Texture array_;
  float darkest_ink_ = 1.0f;
  int level_count_ = 0;
};

}  // namespace hatchlight::npr
