#pragma once
// Draws the visible surfaces in ink: tone from N·L through the tonal art map, crossing
// hatch where the visibility texture says shadow. Reads the visibility texture only —
// never a shadow technique.
#include "frame/gpu_scene.h"
#include "gl/program.h"
#include "npr/style.h"
#include "npr/tam_textures.h"
#include "scene/scene.h"

namespace hatchlight::npr {

struct HatchingInputs {
  glm::mat4 view_projection{1.0f};
  scene::LightPose light;
  GLuint visibility_texture = 0;
  GLuint target_framebuffer = 0;  // colour + the camera depth (read-only)
  int width_px = 0;
  int height_px = 0;
};

class HatchingPass {
 public:
  explicit HatchingPass(const TonalArtMap& map);
  void draw(const frame::GpuScene& scene, const HatchingInputs& inputs, const Style& style);

 private:
  TamTextures tam_;
  gl::Program program_;
};

}  // namespace hatchlight::npr
