#pragma once
// Mixed reality's last pass: where the G-buffer shows no virtual object, the camera plate,
// darkened by ρ where a virtual shadow falls on a real surface, except where the plate
// already shows a real shadow there. Virtual objects keep the ink the hatching pass drew.
#include "view/gbuffer_inputs.h"
#include "scene/plate.h"
#include "gl/fullscreen_triangle.h"
#include "gl/objects.h"
#include "gl/program.h"

namespace hatchlight::frame {

class PlateCompositePass {
 public:
  PlateCompositePass();
  // Uploads a new plate (the textures are reallocated only when its size changes).
  void set_plate(const scene::Plate& plate);
  void draw(const view::GBufferInputs& gbuffer, GLuint visibility_texture,
            GLuint target_framebuffer);

 private:
  gl::Program program_;
  gl::FullscreenTriangle fullscreen_;
  gl::Texture picture_;      // RGB8
  gl::Texture real_shadow_;  // R8
  gl::Texture objects_;      // scene::kPlateObjectSlots × 1 RGBA8: ρ, real
  int width_px_ = 0;
  int height_px_ = 0;
};

}  // namespace hatchlight::frame
