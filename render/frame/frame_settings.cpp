#include "frame/frame_settings.h"

#include <string_view>

#include "scene/scene_controls.h"

namespace hatchlight::frame {
namespace {

// volume.mode's choices: auto, zpass, zfail.
shadows::VolumeCounting volume_counting(std::string_view mode) {
  if (mode == "zpass") return shadows::VolumeCounting::ZPass;
  if (mode == "zfail") return shadows::VolumeCounting::ZFail;
  return shadows::VolumeCounting::Auto;
}

}  // namespace

FrameSettings resolve_frame_settings(const control::ControlState& controls) {
  FrameSettings settings;
  settings.technique = controls.text("technique");
  settings.mode = controls.text("mode") == "mixed" ? FrameMode::Mixed : FrameMode::Normal;
  settings.light = scene::resolve_light_controls(controls);
  // The soft techniques narrow the light's size to float, as they draw with it.
  const float light_radius_m = float(settings.light.radius_m);
  const float light_distance_m = float(settings.light.distance_m);
  settings.shadow = {.map = {.map_size_texels = int(controls.integer("shadow.map_size"))},
                     .pcf = {.taps = int(controls.integer("pcf.taps"))},
                     .volume = {.counting = volume_counting(controls.text("volume.mode"))},
                     .pcss = {.blocker_taps = int(controls.integer("pcss.blocker_samples")),
                              .filter_taps = int(controls.integer("pcss.filter_samples")),
                              .light_radius_m = light_radius_m,
                              .light_distance_m = light_distance_m},
                     .area = {.samples = int(controls.integer("area.samples")),
                              .light_radius_m = light_radius_m,
                              .light_distance_m = light_distance_m}};
  settings.ink = {.style_name = controls.text("style"),
                  .outline_enabled = controls.boolean("outline.enabled"),
                  .outline_width_px = float(controls.number("outline.width_px")),
                  .glow_enabled = controls.boolean("glow.enabled")};
  return settings;
}

}  // namespace hatchlight::frame
