#pragma once
// Camera depth and world normals. Runs only when the camera or the scene changed.
#include "frame/gpu_scene.h"
#include "gl/program.h"

namespace hatchlight::frame {

class GBufferPass {
 public:
  GBufferPass();
  void draw(const GpuScene& scene, GLuint framebuffer, int width_px, int height_px,
            const glm::mat4& view_projection);

 private:
  gl::Program program_;
};

}  // namespace hatchlight::frame
