#pragma once
// What every rendering subcommand sets up the same way: the GL platform, the scene, the
// control state (defaults ← scene's [controls] ← --set), the tonal art map and the renderer.
#include <memory>
#include <string>
#include <vector>

#include "control/control_state.h"
#include "frame/renderer.h"
#include "platform/display_platform.h"

namespace hatchlight::app {

struct ExhibitOptions {
  std::string scene = "default";
  std::vector<std::string> set;  // K=V
  std::string technique;         // empty: keep the scene's / default
  platform::PlatformKind platform = platform::PlatformKind::Surfaceless;
  platform::DisplaySettings display;  // the offscreen size, kms connector and mode, the turn
  // Only the style the controls name gets a tonal art map (11 MB each at 1024 texels, half a
  // second to make): for frames that never switch style (`render`, `bench`). The kiosk makes
  // every style's, so a visitor's switch shows within the frame.
  bool shown_style_only = false;
};

struct Exhibit {
  std::unique_ptr<platform::DisplayPlatform> display;
  control::ControlState controls;
  std::unique_ptr<frame::Renderer> renderer;
};

// GL_RENDERER and GL_VERSION of the current context: which device a frame or a measurement is
// from.
struct GlDevice {
  std::string renderer;  // "llvmpipe (LLVM 15.0.6, 256 bits)", "V3D 4.2"
  std::string version;   // "OpenGL ES 3.2 Mesa 22.3.6"
};
GlDevice current_gl_device();
// "GL_RENDERER | GL_VERSION" of the current context.
std::string gl_device_name();

// Throws std::runtime_error (scene, control or platform errors) with a message for the user.
// The renderer draws the display's picture size (a portrait picture for rotation 90 or 270).
Exhibit open_exhibit(const ExhibitOptions& options);

// The default controls with `style` held to these styles' names (styles.toml's tables).
control::ControlState styled_controls(const std::vector<npr::Style>& styles);

// The renderer's finished picture, as the display takes it.
platform::Picture picture_of(const frame::Renderer& renderer);

}  // namespace hatchlight::app
