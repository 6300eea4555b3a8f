#include "frame/renderer.h"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "shadows/technique_registry.h"

namespace hatchlight::frame {

Renderer::Renderer(scene::Scene scene, int width_px, int height_px, npr::Style style,
                   const npr::TonalArtMap& tonal_art_map)
    : scene_(std::move(scene)),
      style_(style),
      targets_(width_px, height_px),
      gpu_scene_(scene_),
      hatching_pass_(tonal_art_map) {}

shadows::ShadowTechnique& Renderer::technique_for(const std::string& requested) {
  // Created on first use and kept: switching back never recompiles.
  auto found = techniques_.find(requested);
  if (found == techniques_.end()) {
    std::unique_ptr<shadows::ShadowTechnique> technique = shadows::create_technique(requested);
    if (technique == nullptr) {
      if (std::find(reported_missing_.begin(), reported_missing_.end(), requested) ==
          reported_missing_.end()) {
        spdlog::warn("technique '{}' is not in this build; showing pcf", requested);
        reported_missing_.push_back(requested);
      }
      return technique_for("pcf");
    }
    found = techniques_.emplace(requested, std::move(technique)).first;
  }
  return *found->second;
}

FrameView Renderer::frame_view(const control::ControlState& controls) const {
  FrameView view;
  view.width_px = targets_.width_px();
  view.height_px = targets_.height_px();
  view.view = scene_.camera.view();
  view.projection = scene_.camera.projection(float(view.width_px) / float(view.height_px));
  view.view_projection = view.projection * view.view;
  view.light = scene::light_pose(scene_.light, float(controls.number("light.azimuth")),
                                 float(controls.number("light.elevation")),
                                 float(controls.number("light.distance")));
  view.scene = &scene_;
  view.gpu_scene = &gpu_scene_;
  view.controls = &controls;
  view.visibility_framebuffer = targets_.visibility_framebuffer();
  return view;
}

PassesRun Renderer::render(const control::ControlState& controls) {
  PassesRun ran;
  if (!stale_.any()) return ran;
  FrameView view = frame_view(controls);
  if (stale_.gbuffer) {
    gbuffer_pass_.draw(gpu_scene_, targets_.gbuffer_framebuffer(), view.width_px, view.height_px,
                       view.view_projection);
    ran.gbuffer = true;
  }
  if (stale_.visibility || stale_.gbuffer) {
    shadows::ShadowTechnique& technique = technique_for(controls.text("technique"));
    technique.render_visibility(view);
    active_technique_ = std::string(technique.name());
    ran.visibility = true;
  }
  npr::HatchingInputs inputs{view.view_projection, view.light, targets_.visibility_texture(),
                             targets_.output_framebuffer(), view.width_px, view.height_px};
  hatching_pass_.draw(gpu_scene_, inputs, style_);
  ran.shading = true;
  stale_ = {};
  return ran;
}

std::vector<uint8_t> Renderer::read_output_rgba() const {
  std::vector<uint8_t> pixels(size_t(width_px()) * size_t(height_px()) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets_.output_framebuffer());
  glReadPixels(0, 0, width_px(), height_px(), GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

std::vector<float> Renderer::read_visibility() const {
  const size_t count = size_t(width_px()) * size_t(height_px());
  std::vector<uint8_t> texels(count * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets_.visibility_framebuffer());
  glReadPixels(0, 0, width_px(), height_px(), GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  std::vector<float> visibility(count);
  for (size_t i = 0; i < count; ++i) {
    visibility[i] = texels[i * 4 + 3] == 0 ? -1.0f : float(texels[i * 4]) / 255.0f;
  }
  return visibility;
}

}  // namespace hatchlight::frame
