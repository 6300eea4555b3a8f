#pragma once
// What a shadow technique is given each frame: the camera, the light, the scene and the
// framebuffer its visibility goes to. Techniques read this and nothing else of the frame
// (their settings come beside it, as shadows::ShadowSettings).
#include <glm/glm.hpp>

#include "view/gbuffer_inputs.h"
#include "view/gpu_scene.h"
#include "view/screen_bounds.h"
#include "gl/gl.h"
#include "scene/scene.h"

namespace hatchlight::view {

// Occluder distances in the visibility texture are stored as a fraction of this range.
inline constexpr float kOccluderRangeM = 8.0f;

// Stencil bits the G-buffer pass writes per pixel (the visible surface's) and the
// visibility and output framebuffers carry: full-screen passes stencil-test with them so
// only the pixels they concern are shaded.
inline constexpr GLuint kStencilPresent = 1u;   // a surface is visible here
inline constexpr GLuint kStencilReceiver = 2u;  // ... and it receives shadows

// Window coordinates (x, y in pixels with centres at .5, depth 0..1, 1) to world, for
// gbuffer_read.glsl's u_window_to_world: the inverse view-projection after the inverse
// viewport transform, so a full-screen pass needs one matrix per pixel.
inline glm::mat4 window_to_world(const glm::mat4& inverse_view_projection, int width_px,
                                 int height_px) {
  glm::mat4 window_to_ndc(1.0f);
  window_to_ndc[0][0] = 2.0f / float(width_px);
  window_to_ndc[1][1] = 2.0f / float(height_px);
  window_to_ndc[2][2] = 2.0f;
  window_to_ndc[3] = glm::vec4(-1.0f, -1.0f, -1.0f, 1.0f);
  return inverse_view_projection * window_to_ndc;
}

struct FrameView {
  int width_px = 0;
  int height_px = 0;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::mat4 view_projection{1.0f};
  glm::mat4 inverse_view_projection{1.0f};
  scene::LightPose light;
  const scene::Scene* scene = nullptr;
  // The scene's world bounds, computed once when the renderer was built (meshes don't move).
  scene::Aabb caster_bounds;
  scene::Aabb receiver_bounds;  // the receivers' part in the camera's view

  const GpuScene* gpu_scene = nullptr;
  // The camera G-buffer (shaders/gbuffer_read.glsl reads it) ...
  GBufferInputs gbuffer;
  // ... and the RGBA8 visibility target, with the G-buffer's stencil (kStencil* bits; no
  // depth to rely on). A technique clears it to lit and may shade only the receiver pixels
  // that can be in shadow: presence is the G-buffer's, not the visibility's alpha.
  GLuint visibility_framebuffer = 0;
  // The receivers' bounds on screen: no pixel outside it can be in shadow (a technique may
  // narrow it further to the volume where its shadows can be).
  ScreenRect receiver_rect;
  // World points p with dot(clip_plane, (p, 1)) < 0 are not drawn by the passes that draw scene
  // geometry from the camera (a mirror's reflection: nothing behind the mirror may show). The
  // default clips nothing. A view whose view matrix mirrors (determinant < 0) is drawn with
  // glFrontFace(GL_CW) set by the renderer, so front faces stay the outward ones.
  glm::vec4 clip_plane{0.0f, 0.0f, 0.0f, 1.0f};
};

inline bool clips(const FrameView& view) { return view.clip_plane != glm::vec4(0, 0, 0, 1); }

}  // namespace hatchlight::view
