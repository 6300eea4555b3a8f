#pragma once
// The tonal art map on the GPU: six tones in a two-layer RGBA8 array texture whose channels
// overlap by one tone (tam_upload.h), so the two adjacent tones a pixel blends are always in one
// layer — one trilinear fetch per hatch layer, the layer picked by coordinate, not by a branch.
// Every mip level is uploaded from the generator's own images, never glGenerateMipmap, so
// strokes keep their width in texels.
#include "gl/objects.h"
#include "npr/tam_upload.h"

namespace hatchlight::npr {

class TamTextures {
 public:
  explicit TamTextures(const TamUpload& upload);

  GLuint array_texture() const { return array_.get(); }
  float darkest_ink() const { return darkest_ink_; }
  int level_count() const { return level_count_; }

 private:
  gl::Texture array_;
  float darkest_ink_ = 1.0f;
  int level_count_ = 0;
};

}  // namespace hatchlight::npr
