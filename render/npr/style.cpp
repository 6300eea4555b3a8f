#include "npr/style.h"

#include <cmath>

namespace hatchlight::npr {

glm::vec3 srgb_to_linear(const glm::vec3& srgb) {
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    float c = srgb[i];
    out[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  }
  return out;
}

}  // namespace hatchlight::npr
