#pragma once
// How finely an imported model is drawn, from the pixels it covers: the kiosk's camera is fixed,
// so each object's size on screen is known when its scene is prepared for a render size. Pure
// arithmetic (no mesh, no library), so the rule is tested on numbers alone.
#include <cstdint>

#include "scene/mesh.h"
#include "scene/scene.h"

namespace hatchlight::scene {

// About one triangle per 8 px² of projected area: below that a triangle's shading and outline
// are no longer told apart from its neighbours'.
inline constexpr double kPixelsPerDrawnTriangle = 8.0;
// Never fewer: a small or far model keeps a recognisable outline.
inline constexpr std::uint64_t kMinDrawnTriangles = 64;
// The drawn surface stays within half a pixel of the file's: its silhouette and outlines land on
// the same pixels as the full-resolution model's.
inline constexpr double kDrawnErrorPx = 0.5;
// The shadow caster (light depth pass, volumes' silhouettes) stays within one pixel of the file's
// surface: a shadow edge moves by at most 1 px times the shadow's magnification (receiver's
// distance from the light over the caster's). The render tests hold a shadow to 2 % of its
// receiver's pixels on the other side of 0.5 from the exact reference; a 1.6-million-triangle
// scan's caster measures 0.05 % there (tests/render/model_detail_render_test.cpp).
inline constexpr double kCasterErrorPx = 1.0;
// The caster has at most this share of the drawn triangles.
inline constexpr double kCasterTriangleShare = 0.25;

// Triangles for a model covering `projected_area_px2` pixels: area / 8, at least 64.
std::uint64_t triangle_budget(double projected_area_px2);

// World size of `pixels` pixels at `distance_m` in front of a perspective camera with a
// vertical field of view of `fov_y_deg` drawn `height_px` pixels high.
double pixel_footprint_m(double pixels, double distance_m, double fov_y_deg, int height_px);

// What a placed object's bounds (world space) cover seen by `camera` at width_px × height_px:
// its bounding sphere's projected disc, clipped to the screen's area; and the distance of its
// nearest point from the eye (the near plane's at least), where a pixel is smallest.
struct ScreenCoverage {
  double area_px2 = 0.0;
  double nearest_m = 0.0;
};
ScreenCoverage screen_coverage(const Aabb& world_bounds, const Camera& camera, int width_px,
                               int height_px);

struct DetailTarget {
  std::uint64_t drawn_triangles = 0;
  double drawn_error_m = 0.0;  // world units: half a pixel at the nearest point
  std::uint64_t caster_triangles = 0;
  double caster_error_m = 0.0;  // one pixel there
};
DetailTarget detail_target(const ScreenCoverage& coverage, const Camera& camera, int height_px);

}  // namespace hatchlight::scene
