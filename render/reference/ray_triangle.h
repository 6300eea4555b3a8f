#pragma once
// Watertight ray–triangle intersection (Woop, Benthin and Wald, JCGT 2013): a ray through an
// edge or vertex shared by two triangles hits at least one of them, so no light leaks through
// a closed mesh's seams. Zero-area and edge-on triangles never hit (and produce no NaN).
#include <optional>

#include "reference/ray.h"

namespace hatchlight::reference {

// Per-ray constants of the shear that maps the ray to +z through the origin.
class RayShear {
 public:
  explicit RayShear(const Ray& ray);

  // t and the barycentrics of a, b, c when the ray hits `triangle` within (t_min, t_max).
  std::optional<Hit> intersect(const Triangle& triangle) const;

 private:
  Ray ray_;
  int kx_ = 0, ky_ = 1, kz_ = 2;
  float shear_x_ = 0.0f, shear_y_ = 0.0f, shear_z_ = 1.0f;
};

}  // namespace hatchlight::reference
