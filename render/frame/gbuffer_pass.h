#pragma once
// Camera depth, normals, per-layer hatch coordinates and their mip level. Runs only when
// the camera, the scene or the style changed.
#include "view/gpu_scene.h"
#include "gl/program.h"
#include "npr/style.h"

namespace hatchlight::frame {

struct GBufferSettings {
  glm::mat4 view_projection{1.0f};
  float light_hatch_angle_deg = 0.0f;
  float shadow_hatch_angle_deg = 90.0f;
  // Tiles of the tonal art map per unit of the meshes' hatch coordinates: the style's
  // hatch_density x npr::tiles_per_hatch_unit.
  float hatch_density = 1.0f;
  int tam_size_texels = 1024;
  int tam_level_count = 11;
  glm::vec4 clip_plane{0.0f, 0.0f, 0.0f, 1.0f};  // view::FrameView::clip_plane
  // A reflection: drawn only on the pixels where `mask_gbuffer` (the camera's G-buffer) shows
  // object `mask_object_id` (index + 1: its mirror); 0 draws everywhere.
  GLuint mask_gbuffer = 0;
  GLuint mask_object_id = 0;
};

class GBufferPass {
 public:
  GBufferPass();
  void draw(const view::GpuScene& scene, GLuint framebuffer, int width_px, int height_px,
            const GBufferSettings& settings);

 private:
  gl::Program program_;
};

}  // namespace hatchlight::frame
