#include "reference/ray_triangle.h"

#include <cmath>
#include <utility>

namespace hatchlight::reference {

RayShear::RayShear(const Ray& ray) : ray_(ray) {
  const glm::vec3 magnitude = glm::abs(ray.direction);
  kz_ = magnitude.x > magnitude.y ? (magnitude.x > magnitude.z ? 0 : 2)
                                  : (magnitude.y > magnitude.z ? 1 : 2);
  kx_ = (kz_ + 1) % 3;
  ky_ = (kx_ + 1) % 3;
  // Keep the winding: a flipped dominant axis would mirror the sheared triangle.
  if (ray.direction[kz_] < 0.0f) std::swap(kx_, ky_);
  // A zero direction has no dominant axis; leave shear_z_ infinite-free and let det reject.
  const float dz = ray.direction[kz_] != 0.0f ? ray.direction[kz_] : 1.0f;
  shear_x_ = ray.direction[kx_] / dz;
  shear_y_ = ray.direction[ky_] / dz;
  shear_z_ = 1.0f / dz;
}

std::optional<Hit> RayShear::intersect(const Triangle& triangle) const {
  const glm::vec3 a = triangle.a - ray_.origin;
  const glm::vec3 b = triangle.b - ray_.origin;
  const glm::vec3 c = triangle.c - ray_.origin;
  const float ax = a[kx_] - shear_x_ * a[kz_], ay = a[ky_] - shear_y_ * a[kz_];
  const float bx = b[kx_] - shear_x_ * b[kz_], by = b[ky_] - shear_y_ * b[kz_];
  const float cx = c[kx_] - shear_x_ * c[kz_], cy = c[ky_] - shear_y_ * c[kz_];
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
  // On an edge in float: decide in double so the two triangles sharing it agree.
  if (u == 0.0f || v == 0.0f || w == 0.0f) {
    u = float(double(cx) * double(by) - double(cy) * double(bx));
    v = float(double(ax) * double(cy) - double(ay) * double(cx));
    w = float(double(bx) * double(ay) - double(by) * double(ax));
  }
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return std::nullopt;
  const float det = u + v + w;
  if (det == 0.0f || !std::isfinite(det)) return std::nullopt;  // zero-area or edge-on
  const float scaled_t = u * shear_z_ * a[kz_] + v * shear_z_ * b[kz_] + w * shear_z_ * c[kz_];
  const float t = scaled_t / det;
  if (!(t > ray_.t_min && t < ray_.t_max)) return std::nullopt;
  Hit hit;
  hit.t = t;
  hit.barycentric = glm::vec3(u, v, w) / det;
  return hit;
}

}  // namespace hatchlight::reference
