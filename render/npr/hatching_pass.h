#pragma once
// Inks the visible surfaces over the G-buffer (stencil: surface pixels only): tone from N·L through
// the tonal art map, crossing hatch where the visibility texture says shadow. Reads the visibility
// texture only — never a shadow technique.
#include <array>
#include <cstdint>
#include <map>
#include <optional>

#include "view/gbuffer_inputs.h"
#include "view/screen_bounds.h"
#include "gl/fullscreen_triangle.h"
#include "gl/program.h"
#include "npr/environment_backdrop.h"
#include "npr/hatch_ink_cache.h"
#include "npr/style.h"
#include "npr/tam_textures.h"
#include "scene/scene.h"

namespace hatchlight::npr {

struct HatchingInputs {
  view::GBufferInputs gbuffer;
  scene::LightPose light;
  GLuint visibility_texture = 0;
  GLuint target_framebuffer = 0;     // with the G-buffer's stencil (view/frame_view.h bits)
  view::ScreenRect surface_rect;     // the surfaces' screen bounds; outside is paper
  const TamTextures* tam = nullptr;  // the style's tonal art map
  // The outline mask (npr/outline_pass.h, R8) laid in the outline ink by this pass (its own
  // pass would cost a full-screen blend); 0: none.
  GLuint outline_edges = 0;
  std::uint64_t outline_edges_version = 0;  // OutlinePass::edges_version() of the mask
  glm::vec3 outline_ink_srgb{0.0f};
};

// Ink: sRGB-encoded colour into an RGBA8 target. ToneTarget: the tone the ink is asked to
// reproduce (float bits, 0 black ... 1 paper) into an R32UI target with no stencil.
enum class HatchingOutput { Ink, ToneTarget };

class HatchingPass {
 public:
  // With a projector the shader adds its slide's light (shaders/projector.glsl), with an
  // environment its probe's irradiance (shaders/environment.glsl; irradiance_only = false: the
  // probe is the backdrop too); without, that code is not compiled in. `light`: the scene's
  // light type (fixed for the scene), whose first-frame variant is built here, so a shader that
  // fails to build fails the scene's load, not a frame.
  explicit HatchingPass(const std::optional<scene::Projector>& projector,
                        const std::optional<scene::Environment>& environment = std::nullopt,
                        scene::LightType light = scene::LightType::Point);
  void draw(const HatchingInputs& inputs, const Style& style,
            HatchingOutput output = HatchingOutput::Ink);
  // The G-buffers were redrawn: the tonal art map's texels kept for them (hatch_ink_cache.h)
  // are read again.
  void invalidate_ink_cache() { ink_cache_.invalidate(); }
  // Builds the variant that draws from the ink cache (the scene light's, with outlines): what
  // a still camera's second frame, the first light move after a load, draws. The kiosk's
  // warm-up calls it, so a visitor's first turn of the knob links no shader.
  void link_ink_cache_variant(scene::LightType light);

 private:
  gl::Texture ink_ramp_;
  Style ramp_style_;  // the style ink_ramp_ was made for
  std::array<uint8_t, 4> paper_rgba_{};
  // The shader's variants by kVariant* bits (hatching_pass.cpp): the scene light's ink with
  // outlines from the map made at once, the rest when first asked (each linked program holds
  // about 1.5 MB in the driver, so none is made that the scene cannot draw).
  const gl::Program& program(unsigned variant);
  std::map<unsigned, gl::Program> programs_;
  HatchInkCache ink_cache_;
  gl::FullscreenTriangle fullscreen_;
  std::optional<scene::Projector> projector_;
  gl::Texture gobo_;  // the projector's slide

  // With an [environment]: its SH coefficients, intensity / π, and (irradiance_only = false)
  // the backdrop.
  std::optional<scene::ShCoefficients> environment_sh_;
  float environment_scale_ = 0.0f;
  std::optional<EnvironmentBackdrop> backdrop_;
};

}  // namespace hatchlight::npr
