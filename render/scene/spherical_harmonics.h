#pragma once
// Irradiance from nine spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001, "An
// Efficient Representation for Irradiance Environment Maps"): radiance projected once onto
// the real SH basis up to l = 2 (solid-angle weighted), irradiance E(n) evaluated from the nine
// coefficients with the paper's constants c1..c5 (its eq. 13). shaders/environment.glsl
// evaluates the same formula; the two must stay alike.
#include <array>

#include <glm/glm.hpp>

namespace hatchlight::scene {

inline constexpr int kShCoefficientCount = 9;

// Per RGB channel, in the order L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22; the basis in the
// coordinates the directions are given in (here: world x, y, z).
using ShCoefficients = std::array<glm::vec3, kShCoefficientCount>;

// Y_lm at a unit direction, in the order above.
std::array<float, kShCoefficientCount> sh_basis(const glm::vec3& direction);

// Sums radiance × Y_lm × solid angle, in double (a probe has up to millions of texels).
class ShProjection {
 public:
  void add(const glm::vec3& direction, const glm::vec3& radiance, double solid_angle_sr);
  ShCoefficients coefficients() const;

 private:
  std::array<glm::dvec3, kShCoefficientCount> sum_{};
};

// E(n), in the radiance's units × sr (a uniform radiance L gives π L). May ring below zero
// near a very bright, small source; callers clamp.
glm::vec3 sh_irradiance(const ShCoefficients& coefficients, const glm::vec3& normal);

}  // namespace hatchlight::scene
