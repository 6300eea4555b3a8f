#pragma once
// Pictures from PNG files for a scene (issue 14): a billboard's sprite (`sprite = "PATH.png"`,
// its alpha is the cut-out) and the projector's slide (`gobo = "PATH.png"`, its luminance is the
// glass). Read through image/png_decode.h, size-capped before the pixels are decoded; one byte a
// texel, rows bottom to top (v up, as the quad's uv and GL's textures run).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "control/util/result.h"

namespace hatchlight::scene {

inline constexpr int kMaxPictureSidePx = 4096;
inline constexpr long long kMaxPictureTexels = 4096LL * 4096LL;
inline constexpr std::size_t kMaxPictureFileBytes = std::size_t(64) << 20;

struct Picture {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> texels;  // rows bottom to top
};

// A field's value names a picture file rather than a built-in shape or slide.
bool names_picture_file(std::string_view written);

// The error names no path (the caller writes "SCENE:LINE: FIELD: PATH: message").
control::Result<std::shared_ptr<const Picture>, std::string> read_sprite_alpha(
    const std::string& path);
// Linear luminance (Rec. 709 weights on the decoded linear RGB), 255 = clear glass.
control::Result<std::shared_ptr<const Picture>, std::string> read_gobo_luminance(
    const std::string& path);

// Whether a sprite picture is opaque at uv ([0,1]^2, v up): its nearest texel's alpha is at
// least half, as shaders/sprite_alpha.glsl tests it (NEAREST filtering), so the reference
// cuts the same shape.
bool picture_covers(const Picture& picture, const glm::vec2& uv);

}  // namespace hatchlight::scene
