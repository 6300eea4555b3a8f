#include "scene/spherical_harmonics.h"

namespace hatchlight::scene {
namespace {

// The basis' normalisation constants (R&H 2001, eq. 3).
constexpr float kY00 = 0.282095f;
constexpr float kY1 = 0.488603f;
constexpr float kY2Cross = 1.092548f;  // Y2-2, Y2-1, Y21
constexpr float kY20 = 0.315392f;
constexpr float kY22 = 0.546274f;

// The irradiance formula's constants (R&H 2001, eq. 13).
constexpr float kC1 = 0.429043f;
constexpr float kC2 = 0.511664f;
constexpr float kC3 = 0.743125f;
constexpr float kC4 = 0.886227f;
constexpr float kC5 = 0.247708f;

}  // namespace

std::array<float, kShCoefficientCount> sh_basis(const glm::vec3& d) {
  return {kY00,
          kY1 * d.y,
          kY1 * d.z,
          kY1 * d.x,
          kY2Cross * d.x * d.y,
          kY2Cross * d.y * d.z,
          kY20 * (3.0f * d.z * d.z - 1.0f),
          kY2Cross * d.x * d.z,
          kY22 * (d.x * d.x - d.y * d.y)};
}

void ShProjection::add(const glm::vec3& direction, const glm::vec3& radiance,
                       double solid_angle_sr) {
  const std::array<float, kShCoefficientCount> basis = sh_basis(direction);
  for (int i = 0; i < kShCoefficientCount; ++i) {
    sum_[size_t(i)] += glm::dvec3(radiance) * (double(basis[size_t(i)]) * solid_angle_sr);
  }
}

ShCoefficients ShProjection::coefficients() const {
  ShCoefficients out;
  for (int i = 0; i < kShCoefficientCount; ++i) out[size_t(i)] = glm::vec3(sum_[size_t(i)]);
  return out;
}

glm::vec3 sh_irradiance(const ShCoefficients& L, const glm::vec3& n) {
  const float x = n.x, y = n.y, z = n.z;
  return kC1 * L[8] * (x * x - y * y) + kC3 * L[6] * z * z + kC4 * L[0] - kC5 * L[6] +
         2.0f * kC1 * (L[4] * x * y + L[7] * x * z + L[5] * y * z) +
         2.0f * kC2 * (L[3] * x + L[1] * y + L[2] * z);
}

}  // namespace hatchlight::scene
