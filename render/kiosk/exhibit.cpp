#include "kiosk/exhibit.h"

#include <stdexcept>
#include <vector>

#include <spdlog/spdlog.h>

#include "kiosk/process_memory.h"
#include "npr/style_file.h"
#include "scene/scene.h"
#include "scene/scene_controls.h"

namespace hatchlight::app {

GlDevice current_gl_device() {
  const auto text = [](GLenum name) {
    const char* value = reinterpret_cast<const char*>(glGetString(name));
    return std::string(value != nullptr ? value : "?");
  };
  return {.renderer = text(GL_RENDERER), .version = text(GL_VERSION)};
}

std::string gl_device_name() {
  const GlDevice device = current_gl_device();
  return device.renderer + " | " + device.version;
}

control::ControlState styled_controls(const std::vector<npr::Style>& styles) {
  control::ControlState controls;
  controls.limit_choices("style", npr::style_names(styles));
  return controls;
}

Exhibit open_exhibit(const ExhibitOptions& options) {
  Exhibit exhibit;
  scene::Scene scene = scene::load_scene_file(scene::resolve_scene_path(options.scene));
  std::vector<npr::Style> styles = npr::load_shipped_styles();
  exhibit.controls = scene::initial_controls(scene, options.set, styled_controls(styles));
  // After --set, so that --technique wins; its errors name the option the user typed.
  if (!options.technique.empty()) {
    scene::apply_tokens(exhibit.controls, {"technique=" + options.technique}, "--technique");
  }

  exhibit.display = platform::open_platform(options.platform, options.display);
  const platform::DisplayPlatform& display = *exhibit.display;
  const platform::PixelSize picture = display.picture_size();
  spdlog::info("{}: {}, {} {}, rotation {}, mirror {} (the picture {}x{})", display.name(),
               gl_device_name(), display.connector_name(), display.mode_name(),
               display.transform().rotation_deg, platform::mirror_name(display.transform().mirror),
               picture.width_px, picture.height_px);
  if (options.shown_style_only) {
    std::erase_if(styles, [&](const npr::Style& style) {
      return style.name != exhibit.controls.text("style");
    });
  }
  exhibit.renderer = std::make_unique<frame::Renderer>(std::move(scene), picture.width_px,
                                                       picture.height_px, std::move(styles));
  release_freed_memory();  // the tonal art maps' CPU copies, now in the driver
  return exhibit;
}

platform::Picture picture_of(const frame::Renderer& renderer) {
  return {renderer.output_framebuffer(), renderer.output_texture()};
}

}  // namespace hatchlight::app
