#pragma once
// An environment probe's texels as directions: where each looks and how much of the sphere it
// covers, for the two layouts a scene file may give. Pure maths, no files.
//
// Equirectangular (W × H, rows top to bottom): column u = (x + 0.5) / W is the azimuth about +y
// from +z towards +x (u = 0.25: +x, as light.azimuth); row v = (y + 0.5) / H the angle from +y
// (top row: up).
// Cube (six square faces, in the order +x, -x, +y, -y, +z, -z): OpenGL's cube-map convention
// (GL_TEXTURE_CUBE_MAP_POSITIVE_X ... as seen from inside, each face's first row its t = 0):
// the side faces have +y at their top; +y's top edge is -z, -y's top edge is +z.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/spherical_harmonics.h"

namespace hatchlight::scene {

enum class ProbeLayout { Equirect, Cube };

struct RadianceProbe {
  ProbeLayout layout = ProbeLayout::Equirect;
  int width = 0;   // equirect: W; cube: a face's side
  int height = 0;  // equirect: H; cube: a face's side
  // Linear RGB, rows top to bottom; a cube's faces one after the other in the order above.
  std::vector<glm::vec3> radiance;

  size_t texel_count() const { return radiance.size(); }
};

// The unit direction through texel `index`'s centre, in the probe's own frame.
glm::vec3 texel_direction(const RadianceProbe& probe, size_t index);
// The solid angle the texel covers, exactly (its corners on the sphere); sums to 4π.
double texel_solid_angle_sr(const RadianceProbe& probe, size_t index);
// The texel a unit direction (probe frame) falls in.
size_t texel_towards(const RadianceProbe& probe, const glm::vec3& direction);

// The rotation about +y by rotate_deg (as azimuth: +z towards +x) from the probe's frame to
// the world's.
glm::mat3 probe_to_world(float rotate_deg);

// The probe's radiance on the SH basis, in world directions.
ShCoefficients project_onto_sh(const RadianceProbe& probe, float rotate_deg);

}  // namespace hatchlight::scene

namespace hatchlight::scene {

// Rec. 709 luminance of linear RGB: what the ink shows of a colour (the shader's weights too).
float radiance_luminance(const glm::vec3& rgb);

// The brightest radiance a probe texel may hold. A captured sun is about 10^9 in a probe
// exposed for the sky at 1; past 10^12 the file is garbage (an RGBE exponent byte of 255
// decodes to ~10^38, which overflows the sums).
inline constexpr float kMaxProbeRadiance = 1e12f;

// The first texel that is NaN, infinite, negative or over kMaxProbeRadiance, described
// ("texel (3, 7) of face +y is NaN"), or empty when all are good.
std::string find_bad_radiance(const RadianceProbe& probe);

// The probe's luminance × intensity as tone (0..255, clamped at 1), equirectangular in world
// directions (rotation applied), `width` × `height` texels, rows top to bottom.
std::vector<uint8_t> backdrop_tone(const RadianceProbe& probe, float rotate_deg, float intensity,
                                   int width, int height);

}  // namespace hatchlight::scene
