#pragma once
// What a shadow technique is given each frame: the camera, the light, the scene and the
// framebuffer its visibility goes to. Techniques read this and nothing else of the frame.
#include <glm/glm.hpp>

#include "control/control_state.h"
#include "frame/gbuffer_inputs.h"
#include "frame/gpu_scene.h"
#include "gl/gl.h"
#include "scene/scene.h"

namespace hatchlight::frame {

// Occluder distances in the visibility texture are stored as a fraction of this range.
inline constexpr float kOccluderRangeM = 8.0f;

struct FrameView {
  int width_px = 0;
  int height_px = 0;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::mat4 view_projection{1.0f};
  glm::mat4 inverse_view_projection{1.0f};
  scene::LightPose light;
  const scene::Scene* scene = nullptr;
  const GpuScene* gpu_scene = nullptr;
  const control::ControlState* controls = nullptr;
  // The camera G-buffer (shaders/gbuffer_read.glsl reads it) ...
  GBufferInputs gbuffer;
  // ... and the RGBA8 visibility target, colour only.
  GLuint visibility_framebuffer = 0;
};

}  // namespace hatchlight::frame
