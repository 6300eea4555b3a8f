#pragma once
// What the hatching reads at each surface pixel that does not move with the light, kept while
// a G-buffer is unchanged (shaders/hatch_ink_cache.frag, layout in ink_cache_layout.glsl): the
// tonal art map's texels at the hatch coordinates and their level (only the tone that picks
// among them changes), the normal, and the outline mask. One RGBA32UI texel a pixel (both
// hatches' six knots, unorm8 each; the normal or an outline mark) replaces two to four
// trilinear fetches of the map, the G-buffer's fetch and the mask's in each frame of a moving
// light. Made on the second frame drawn over the same G-buffer: a moving camera redraws the
// G-buffer every frame and would pay for a cache it never reads.
#include <cstdint>
#include <vector>

#include "gl/colour_target.h"
#include "gl/fullscreen_triangle.h"
#include "gl/program.h"
#include "npr/tam_textures.h"
#include "view/gbuffer_inputs.h"
#include "view/screen_bounds.h"

namespace hatchlight::npr {

class HatchInkCache {
 public:
  HatchInkCache();
  // Every G-buffer was redrawn (camera, scene or style changed): no cached texel holds.
  void invalidate();
  // The cache of `gbuffer` with `tam` and the outline mask `outline_edges` (0: none) as it is
  // at `outline_version` (npr/outline_pass.h), made now if this is the second ask since the
  // G-buffer was drawn or the mask changed; 0 (draw from the map) on the first. Leaves the
  // framebuffer and units 1 to 4 bound to its own pass; the caller binds its own afterwards.
  GLuint texture_for(const view::GBufferInputs& gbuffer, const view::ScreenRect& surface_rect,
                     const TamTextures& tam, GLuint outline_edges, std::uint64_t outline_version);

 private:
  struct Entry {
    GLuint gbuffer_texture = 0;
    int width_px = 0;
    int height_px = 0;
    gl::ColourTarget target;
    const TamTextures* tam = nullptr;  // what the cached texels were read from
    view::ScreenRect rect;             // where (the surfaces' bounds)
    GLuint outline_edges = 0;          // the mask marked in it, 0: none
    std::uint64_t outline_version = 0;
    int asks = 0;  // since the G-buffer was drawn
    bool valid = false;
  };
  void fill(Entry& entry, const view::GBufferInputs& gbuffer);

  // Made at once with the outline mask (outlines are on by default), without it when first
  // asked: a shader compiled in a frame would cost that frame.
  gl::Program outline_program_;
  gl::Program program_;
  gl::FullscreenTriangle fullscreen_;
  std::vector<Entry> entries_;  // one per G-buffer (the camera's, each mirror's)
};

}  // namespace hatchlight::npr
