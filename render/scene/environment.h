#pragma once
// A scene's [environment]: light from an environment probe, as the hatching uses it. Made once
// at load (scene/environment_probe.h); the probe's texels are not kept.
#include <cstdint>
#include <string>
#include <vector>

#include "scene/spherical_harmonics.h"

namespace hatchlight::scene {

// The most a probe may be scaled by: a probe stored at some exposure is brought to the scene's.
inline constexpr float kMaxEnvironmentIntensity = 100.0f;

struct Environment {
  std::string probe_path;  // as resolved (a cube's +x face)
  float intensity = 1.0f;
  float rotate_deg = 0.0f;  // about +y, as light.azimuth (+z towards +x)
  // True: the background stays paper. False: the probe's luminance in the view direction is
  // the backdrop, hatched.
  bool irradiance_only = true;
  // The probe's radiance on the SH basis in world directions (rotation applied, intensity not).
  // The hatching adds tone intensity × max(luminance(E(n)), 0) / π (clamped at paper): a probe
  // of uniform radiance 1 at intensity 1 lights every surface to paper.
  ShCoefficients radiance_sh{};
  // irradiance_only = false: the backdrop's tone, min(intensity × luminance(L), 1) in 0..255,
  // equirectangular in world directions (scene/radiance_probe.h's layout), rows top to bottom.
  int backdrop_width_texels = 0;
  int backdrop_height_texels = 0;
  std::vector<uint8_t> backdrop_tone;
};

}  // namespace hatchlight::scene
