#pragma once
// Outlines: silhouettes and creases found in the camera G-buffer (shaders/outline_edges.frag:
// depth edges as the second difference of 1/z relative to the centre's, so no false edges on
// a floor at grazing angles; normal discontinuities past a crease angle; surface next to
// background), a constant width in pixels, laid in the style's ink by the hatching pass
// (HatchingInputs::outline_edges) of the camera and of each mirror's reflection.
// Trade-off: the edge mask costs ~17 taps a pixel but is kept until the camera, scene, style
// or width change (a kiosk's camera is still), so a moving light pays one tap a pixel to lay
// it; the width is rounded to whole pixels (no anti-aliasing: lines are pen-sharp, and
// mixing a binary mask in sRGB is exact).
#include <cstdint>

#include <glm/glm.hpp>

#include "view/gbuffer_inputs.h"
#include "view/screen_bounds.h"
#include "gl/fullscreen_triangle.h"
#include "gl/colour_target.h"
#include "gl/program.h"

namespace hatchlight::npr {

struct OutlineSettings {
  float width_px = 1.5f;  // rounded; below 0.5 draws none
  float near_m = 0.1f;    // the camera's planes, for 1/z from window depth
  float far_m = 60.0f;
  glm::vec3 ink_srgb{0.0f};
};

// Edge tests (outline_edges.frag). 2 %: the relative 1/z kink of a step; smooth tubes
// curve less than this over a few pixels. 35 deg: sharper than the knot's facets turn.
inline constexpr float kOutlineDepthEdgeRatio = 0.02f;
inline constexpr float kOutlineCreaseDeg = 35.0f;

class OutlinePass {
 public:
  OutlinePass(int width_px, int height_px);
  // The G-buffer changed: the next draw finds the edges again.
  void invalidate_edges() { edges_radius_px_ = 0; }
  // The edge mask (R8, 1 on an outline) for the hatching to lay (one fetch there instead of a
  // blended pass of its own), found first when the G-buffer or the width changed since; 0 when
  // there are none to draw (width below 0.5, no surface).
  GLuint edges(const view::GBufferInputs& gbuffer, const view::ScreenRect& surface_rect,
               const OutlineSettings& settings);
  // Changes each time edges() finds the edges again (what the hatching's cache holds of them,
  // npr/hatch_ink_cache.h, is then stale).
  std::uint64_t edges_version() const { return edges_version_; }

 private:
  gl::ColourTarget edges_;
  int edges_radius_px_ = 0;  // the radius edges_ was found with; 0: stale
  std::uint64_t edges_version_ = 0;
  gl::Program find_edges_;
  gl::FullscreenTriangle fullscreen_;
};

}  // namespace hatchlight::npr
