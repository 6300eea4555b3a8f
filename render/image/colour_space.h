#pragma once
// sRGB's transfer functions (IEC 61966-2-1, exact: not a 2.2 power law) and Rec. 709
// luminance of linear light: the one definition of each that pictures, probes, styles and the
// ink's measured tone share. (The shaders have their own GLSL forms.)
#include <cmath>

namespace hatchlight::image {

inline float srgb_to_linear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// Clamped to [0, 1] first: encoding is for display.
inline float linear_to_srgb(float linear) {
  const float c = linear < 0.0f ? 0.0f : (linear > 1.0f ? 1.0f : linear);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

inline float rec709_luminance(float red, float green, float blue) {
  return 0.2126f * red + 0.7152f * green + 0.0722f * blue;
}

}  // namespace hatchlight::image
