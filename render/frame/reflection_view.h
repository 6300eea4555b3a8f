#pragma once
// Planar mirrors (issue 19): each mirror plane the camera sees the front of is a second
// FrameView — the camera's view composed with the reflection about the plane, nothing drawn
// behind the plane (FrameView::clip_plane) — run through the frame's own passes (G-buffer, the
// active technique's visibility, hatching, outlines) into render targets of its own, scissored
// to the mirror's screen rectangle, then laid into the mirror's pixels (mirror_composite_pass.h).
// Techniques see only a FrameView, so every one shadows the reflection as it shadows the world.
// Re-runs: the reflected G-buffers with the camera's G-buffer (the camera is the scene's), the
// visibility with the light, the ink with every frame that inks. A scene without mirrors makes
// none of this (the renderer holds no ReflectionViews).
#include <functional>
#include <memory>
#include <vector>

#include "frame/gbuffer_pass.h"
#include "frame/mirror_composite_pass.h"
#include "frame/render_targets.h"
#include "npr/hatching_pass.h"
#include "npr/outline_pass.h"
#include "scene/mirror_planes.h"
#include "view/frame_view.h"

namespace hatchlight::frame {

// Nothing within this fraction of the scene's size of a mirror's plane is drawn in its
// reflection (the mirror's own face, rounding), nor anything behind it.
inline constexpr float kMirrorClipOffsetPerSceneScale = 1e-5f;

// The mirror planes of `scene` its camera sees (scene::mirror_planes at the camera's eye).
std::vector<scene::MirrorPlane> camera_mirror_planes(const scene::Scene& scene);

// The reflection's view of `plane` from `camera_view`: view · reflection, the same projection,
// clipped at the plane (moved off it by clip_offset_m); its targets are left to the caller.
view::FrameView reflected_view(const view::FrameView& camera_view, const scene::MirrorPlane& plane,
                               float clip_offset_m);

class ReflectionViews {
 public:
  // `planes`: camera_mirror_planes(scene), at most scene::kMaxMirrorPlanes, not empty.
  ReflectionViews(const scene::Scene& scene, std::vector<scene::MirrorPlane> planes, int width_px,
                  int height_px);

  void draw_gbuffers(GBufferPass& pass, const view::GpuScene& scene, GBufferSettings settings,
                     const view::FrameView& camera_view);
  // `technique(view)` runs the frame's technique for one reflection.
  void render_visibility(const view::FrameView& camera_view,
                         const std::function<void(const view::FrameView&)>& technique);
  // Inks each reflection (`camera_ink`: the camera's hatching inputs, for the light and the tonal
  // art map; `outline`: null when outlines are off) and lays it into camera_ink's target.
  void draw_ink(npr::HatchingPass& hatching, const npr::HatchingInputs& camera_ink,
                const view::FrameView& camera_view, const npr::Style& style,
                const npr::OutlineSettings* outline);
  // The visibility seen in the mirrors per pixel, rows bottom to top; -1 off the mirrors and
  // where a mirror shows nothing. `bits_framebuffer`: an R32UI target of the frame's size.
  std::vector<float> read_visibility(const view::FrameView& camera_view, GLuint bits_framebuffer);

  // `camera_receivers` grown by the receivers each mirror sees: the bounds the camera's view and
  // every reflection fit the light to, so all draw the same light depth map.
  scene::Aabb receivers_with_reflected(const scene::Aabb& camera_receivers) const;

  std::size_t plane_count() const { return planes_.size(); }
  const scene::MirrorPlane& plane(std::size_t i) const { return planes_[i]->plane; }
  // The reflection of plane i as its passes see it.
  view::FrameView view(std::size_t i, const view::FrameView& camera_view) const;

 private:
  struct Plane {
    Plane(const scene::MirrorPlane& p, int width_px, int height_px)
        : plane(p), targets(width_px, height_px), outlines(width_px, height_px) {}
    scene::MirrorPlane plane;
    RenderTargets targets;
    npr::OutlinePass outlines;
    view::ScreenRect rect;  // the face on screen
  };
  // Runs `draw(plane, its view)` for each plane with a face on screen, clockwise front faces.
  void for_each_plane(const view::FrameView& camera_view,
                      const std::function<void(Plane&, const view::FrameView&)>& draw);
  MirrorCompositeInputs composite_inputs(const Plane& plane, const view::FrameView& camera_view,
                                         GLuint reflected_texture, GLuint target) const;

  scene::Aabb receiver_bounds_;      // the scene's receivers
  scene::Aabb reflected_receivers_;  // their parts the mirrors see
  scene::Aabb surface_bounds_;
  float clip_offset_m_;
  std::vector<std::unique_ptr<Plane>> planes_;
  MirrorCompositePass composite_;
};

}  // namespace hatchlight::frame
