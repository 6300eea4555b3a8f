#pragma once
// The tonal art map on the GPU: six tones in two RGBA8 textures whose channels overlap
// by one tone (dark: 0,1,2,3; light: 3,4,5,paper), so any two adjacent tones a pixel
// blends are in one texture — one trilinear fetch per hatch layer. Every mip level is
// uploaded from the generator's own images, never glGenerateMipmap, so strokes keep their
// width in texels at every level.
#include "gl/objects.h"
#include "npr/tonal_art_map.h"

namespace hatchlight::npr {

class TamTextures {
 public:
  static constexpr int kToneCount = 6;
  explicit TamTextures(const TonalArtMap& map);  // map.tone_count() must be kToneCount

  GLuint dark() const { return dark_.get(); }
  GLuint light() const { return light_.get(); }
  float darkest_ink() const { return darkest_ink_; }

 private:
  gl::Texture dark_;
  gl::Texture light_;
  float darkest_ink_ = 1.0f;
};

}  // namespace hatchlight::npr
