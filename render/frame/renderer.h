#pragma once
// The frame: G-buffer → shadow technique → visibility → ink. Each pass re-runs only when
// its inputs changed; when nothing changed, render() draws nothing.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/control_state.h"
#include "frame/frame_settings.h"
#include "frame/gbuffer_pass.h"
#include "view/gpu_scene.h"
#include "frame/pass_invalidation.h"
#include "scene/plate.h"
#include "frame/plate_composite_pass.h"
#include "frame/reflection_view.h"
#include "frame/render_targets.h"
#include "npr/hatching_pass.h"
#include "npr/glow_pass.h"
#include "npr/outline_pass.h"
#include "npr/style.h"
#include "npr/tam_textures.h"
#include "npr/tonal_art_map.h"
#include "scene/scene.h"
#include "shadows/scene_preparation.h"
#include "shadows/shadow_technique.h"

namespace hatchlight::frame {

struct PassesRun {
  bool gbuffer = false;
  bool visibility = false;
  bool shading = false;  // ink and outlines
  // Per-pass wall time with glFinish between passes; measured only when pass timing is on
  // (it stalls the pipeline, so frames are slower while it is).
  double gbuffer_ms = 0.0;
  double visibility_ms = 0.0;
  double shading_ms = 0.0;
};

// What a Renderer needs that the CPU alone makes from its scene and styles: a scene load
// makes it on its worker thread, so the frame loop only uploads.
struct PreparedScene {
  std::vector<npr::TamUpload> tonal_art_maps;  // one per style, in the styles' order
  // Empty: each technique makes its part when it first draws the scene.
  std::optional<shadows::ScenePreparation> techniques;
};
PreparedScene prepare_scene(const scene::Scene& scene, const std::vector<npr::Style>& styles);

class Renderer {
 public:
  // `styles`: at least one; the `style` control picks one by name. Each style's tonal art
  // map is made here, so switching styles never stalls a frame.
  Renderer(scene::Scene scene, int width_px, int height_px, std::vector<npr::Style> styles);
  // The same with what the CPU makes already made (prepare_scene(scene, styles)).
  Renderer(scene::Scene scene, int width_px, int height_px, std::vector<npr::Style> styles,
           PreparedScene prepared);

  void invalidate(const StalePasses& stale) { stale_ |= stale; }
  void set_pass_timing(bool enabled) { pass_timing_ = enabled; }
  bool has_stale_passes() const { return stale_.any(); }
  // Runs the stale passes with the given controls; returns what ran (nothing when idle).
  PassesRun render(const control::ControlState& controls);
  // Creates every technique of the build and runs it once with these controls (programs
  // compiled; its maps and targets made small, at their size when first drawn for the frame), so
  // a visitor's first switch to one never stalls a frame on a compile. It
  // runs on a few stand-in triangles, not the scene: as short for a 2^20-triangle scene as for
  // a cube (a scene load warms up one technique per turn of the frame loop); a renderer built
  // without a PreparedScene's techniques part makes it first, on this thread. The next
  // render() draws the scene's frame with the requested technique.
  void warm_up_techniques(const control::ControlState& controls);
  // The same, one technique per call; true once every technique has run.
  bool warm_up_next_technique(const control::ControlState& controls);

  // What technique=auto draws: for a light without a size (light.radius = 0) and with one,
  // the technique and settings (e.g. technique=pcf pcf.taps=16) the bench chose for this
  // scene and device. Empty: pcf at the controls' own settings.
  struct AutoChoice {
    control::Update hard_light;
    control::Update soft_light;
  };
  void set_auto_choice(AutoChoice choice);

  int width_px() const { return targets_.width_px(); }
  int height_px() const { return targets_.height_px(); }
  GLuint output_framebuffer() const { return targets_.output_framebuffer(); }
  GLuint output_texture() const { return targets_.output_texture(); }
  const scene::Scene& scene() const { return scene_; }
  // The style of the last frame drawn (the first style before any).
  const npr::Style& style() const { return styles_[style_index_]; }
  // The technique that produced the last visibility. A requested technique this build lacks,
  // or whose shaders fail to build on this GPU, is replaced by the next simpler one that
  // works (shadows::simpler_technique), said once in the log.
  std::string_view active_technique() const { return active_technique_; }
  // Techniques found unusable so far, with why: "pcss: shader ... failed to compile".
  const std::map<std::string, std::string, std::less<>>& unavailable_techniques() const {
    return unavailable_;
  }

  // Mixed reality: the camera plate that mode=mixed composites over (the ink is redrawn).
  void set_plate(const scene::Plate& plate);

  // Rows bottom to top, as GL reads them.
  std::vector<uint8_t> read_output_rgba() const;
  // The visible object per pixel (its index in the scene + 1; 0 where no surface is), rows
  // bottom to top.
  std::vector<int> read_object_ids() const;
  // The tonal art map's mip level per pixel as the G-buffer chose it (gbuffer.frag's
  // isotropic_lod, in 1/32 steps), rows bottom to top; -1 where no surface is.
  std::vector<float> read_hatch_lods() const;
  // Visibility per pixel, rows bottom to top; -1 where no surface is.
  std::vector<float> read_visibility() const;
  // The tone the ink was asked to reproduce per pixel (0 black ... 1 paper), rows bottom to
  // top; -1 where no surface is. Drawn on request from the current G-buffer and visibility
  // (call after render()), so it costs nothing in frames that do not ask.
  std::vector<float> read_tone_target(const control::ControlState& controls);
  // The visibility of the surface seen in a mirror per pixel (frame/reflection_view.h), rows
  // bottom to top; -1 off the mirrors, where a mirror shows nothing, and in a scene without.
  std::vector<float> read_reflection_visibility(const control::ControlState& controls);
  std::size_t mirror_plane_count() const { return reflections_ ? reflections_->plane_count() : 0; }

 private:
  // The G-buffer's flag word w per pixel (shaders/gbuffer_layout.glsl), rows bottom to top.
  std::vector<std::uint32_t> read_gbuffer_flags() const;
  shadows::ShadowTechnique& technique_for(std::string_view requested);
  void mark_unavailable(std::string_view name, const std::string& why);
  // Runs the requested technique, or the first simpler one that builds and runs.
  shadows::ShadowTechnique& render_visibility(const view::FrameView& view,
                                              const shadows::ShadowSettings& settings,
                                              std::string_view requested);
  view::FrameView frame_view(const scene::LightControls& light) const;
  // The settings of `controls`, or with technique=auto of its choice applied to them.
  FrameSettings resolve_auto(const control::ControlState& controls) const;
  npr::HatchingInputs hatching_inputs(const view::FrameView& view, GLuint target_framebuffer) const;
  // Selects the style named; true when it differs from the one drawn.
  bool select_style(std::string_view name);
  // mode=mixed: the plate over what is not a virtual object (said once while there is none).
  void draw_plate(const view::FrameView& view);

  // The warm-up's view: the frame's, with the stand-in scene in it.
  view::FrameView warm_up_view(const scene::LightControls& light) const;

  scene::Scene scene_;
  std::optional<shadows::ScenePreparation> technique_preparation_;  // handed to each technique
  std::vector<npr::Style> styles_;
  std::vector<npr::TamTextures> tonal_art_maps_;  // one per style
  std::size_t style_index_ = 0;                   // the style the G-buffer and ink were drawn with
  RenderTargets targets_;
  view::GpuScene gpu_scene_;
  // What the warm-up draws instead of the scene: a small sphere over a square, at the camera's
  // target (in view, so every pass of a technique draws something).
  scene::Scene warm_up_scene_;
  view::GpuScene warm_up_gpu_scene_;
  GBufferPass gbuffer_pass_;
  npr::HatchingPass hatching_pass_;
  npr::OutlinePass outline_pass_;
  npr::GlowPass glow_pass_;
  std::map<std::string, std::unique_ptr<shadows::ShadowTechnique>, std::less<>> techniques_;
  std::map<std::string, std::string, std::less<>> unavailable_;
  std::string active_technique_;
  AutoChoice auto_choice_;
  // World bounds of casters, receivers in view and all surfaces: once, not per frame (the
  // camera is the scene's, fixed).
  scene::Aabb caster_bounds_;
  scene::Aabb receiver_bounds_;
  scene::Aabb surface_bounds_;
  std::optional<scene::Aabb> glowing_bounds_;  // none: a glowing billboard (the whole screen)
  StalePasses stale_ = StalePasses::all();
  std::optional<ReflectionViews> reflections_;    // only in a scene with mirrors
  std::optional<PlateCompositePass> plate_pass_;  // made with the first plate
  bool said_no_plate_ = false;                    // mode=mixed before any plate came: said once
  std::size_t techniques_warmed_ = 0;
  bool pass_timing_ = false;
};

}  // namespace hatchlight::frame
