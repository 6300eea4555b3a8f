#include "scene/detail_budget.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatchlight::scene {

std::uint64_t triangle_budget(double projected_area_px2) {
  const double triangles = std::ceil(std::max(0.0, projected_area_px2) / kPixelsPerDrawnTriangle);
  return std::max(kMinDrawnTriangles, std::uint64_t(triangles));
}

double pixel_footprint_m(double pixels, double distance_m, double fov_y_deg, int height_px) {
  const double half_fov_rad = 0.5 * fov_y_deg * std::numbers::pi / 180.0;
  const double screen_height_m = 2.0 * distance_m * std::tan(half_fov_rad);
  return pixels * screen_height_m / double(std::max(1, height_px));
}

ScreenCoverage screen_coverage(const Aabb& world_bounds, const Camera& camera, int width_px,
                               int height_px) {
  const double screen_px2 = double(width_px) * double(height_px);
  const glm::vec3 centre = world_bounds.centre();
  const double radius_m = world_bounds.radius_m();
  const double distance_m = glm::distance(centre, camera.eye_m);
  ScreenCoverage coverage;
  coverage.nearest_m = std::max(double(camera.near_m), distance_m - radius_m);
  if (distance_m <= radius_m) {  // the camera is inside its bounds: it may fill the screen
    coverage.area_px2 = screen_px2;
    return coverage;
  }
  // The sphere's silhouette is a cone of half-angle asin(r / d); on the image plane a disc of
  // radius tan of that, in units of the half screen height.
  const double half_angle_rad = std::asin(radius_m / distance_m);
  const double half_fov_rad = 0.5 * double(camera.fov_y_deg) * std::numbers::pi / 180.0;
  const double radius_px = std::tan(half_angle_rad) / std::tan(half_fov_rad) * 0.5 * height_px;
  coverage.area_px2 = std::min(screen_px2, std::numbers::pi * radius_px * radius_px);
  return coverage;
}

DetailTarget detail_target(const ScreenCoverage& coverage, const Camera& camera, int height_px) {
  DetailTarget target;
  target.drawn_triangles = triangle_budget(coverage.area_px2);
  target.caster_triangles = std::max(
      kMinDrawnTriangles, std::uint64_t(double(target.drawn_triangles) * kCasterTriangleShare));
  target.drawn_error_m =
      pixel_footprint_m(kDrawnErrorPx, coverage.nearest_m, camera.fov_y_deg, height_px);
  target.caster_error_m =
      pixel_footprint_m(kCasterErrorPx, coverage.nearest_m, camera.fov_y_deg, height_px);
  return target;
}

}  // namespace hatchlight::scene
