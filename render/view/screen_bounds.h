#pragma once
// Screen-space bounds of world-space volumes, for scissoring full-screen passes to what
// the scene needs ("compute only what the scene needs"). Pure: glm only, no GL.
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/glm.hpp>

namespace hatchlight::view {

// A pixel rectangle [x0, x1) × [y0, y1), GL window convention (y up from the bottom row).
struct ScreenRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  int width() const { return std::max(x1 - x0, 0); }
  int height() const { return std::max(y1 - y0, 0); }
  bool empty() const { return width() == 0 || height() == 0; }
  bool operator==(const ScreenRect&) const = default;
};

inline ScreenRect full_screen(int width_px, int height_px) { return {0, 0, width_px, height_px}; }

inline ScreenRect intersect(const ScreenRect& a, const ScreenRect& b) {
  ScreenRect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
               std::min(a.y1, b.y1)};
  if (r.empty()) return {};
  return r;
}

// The eight corners of an axis-aligned box.
inline std::array<glm::vec3, 8> box_corners(const glm::vec3& min_m, const glm::vec3& max_m) {
  std::array<glm::vec3, 8> corners;
  for (int i = 0; i < 8; ++i) {
    corners[size_t(i)] = glm::vec3((i & 1) ? max_m.x : min_m.x, (i & 2) ? max_m.y : min_m.y,
                                   (i & 4) ? max_m.z : min_m.z);
  }
  return corners;
}

// The eight corners of the frustum whose clip space is `view_projection` (its NDC cube
// taken back to world space): a light frustum's volume, for example.
inline std::array<glm::vec3, 8> frustum_corners(const glm::mat4& view_projection) {
  const glm::mat4 inverse = glm::inverse(view_projection);
  std::array<glm::vec3, 8> corners;
  for (int i = 0; i < 8; ++i) {
    glm::vec4 ndc((i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f, (i & 4) ? 1.0f : -1.0f, 1.0f);
    glm::vec4 world = inverse * ndc;
    corners[size_t(i)] = glm::vec3(world) / world.w;
  }
  return corners;
}

// The pixels the convex hull of `corners` can cover in the camera `view_projection`,
// clamped to the screen and grown by `margin_px`. A corner on or behind the camera plane
// (w ≤ near epsilon) makes the projection unbounded: the whole screen is returned.
inline ScreenRect project_to_screen(const std::array<glm::vec3, 8>& corners,
                                    const glm::mat4& view_projection, int width_px, int height_px,
                                    int margin_px = 2) {
  const ScreenRect screen = full_screen(width_px, height_px);
  float min_x = 1e30f, min_y = 1e30f, max_x = -1e30f, max_y = -1e30f;
  for (const glm::vec3& corner : corners) {
    glm::vec4 clip = view_projection * glm::vec4(corner, 1.0f);
    if (!(clip.w > 1e-6f)) return screen;
    float x = (clip.x / clip.w * 0.5f + 0.5f) * float(width_px);
    float y = (clip.y / clip.w * 0.5f + 0.5f) * float(height_px);
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }
  if (max_x < 0.0f || max_y < 0.0f || min_x > float(width_px) || min_y > float(height_px)) {
    return {};  // wholly off screen
  }
  // Clamp in float first: a corner close to the camera plane projects far off screen.
  auto clamp_to = [](float v, int hi) { return std::clamp(v, -1.0f, float(hi) + 1.0f); };
  ScreenRect rect{int(std::floor(clamp_to(min_x, width_px))) - margin_px,
                  int(std::floor(clamp_to(min_y, height_px))) - margin_px,
                  int(std::ceil(clamp_to(max_x, width_px))) + margin_px,
                  int(std::ceil(clamp_to(max_y, height_px))) + margin_px};
  return intersect(rect, screen);
}

inline ScreenRect project_box_to_screen(const glm::vec3& min_m, const glm::vec3& max_m,
                                        const glm::mat4& view_projection, int width_px,
                                        int height_px, int margin_px = 2) {
  return project_to_screen(box_corners(min_m, max_m), view_projection, width_px, height_px,
                           margin_px);
}

}  // namespace hatchlight::view
