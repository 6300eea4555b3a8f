// Headless rendering on Mesa (llvmpipe in CI): EGL_MESA_platform_surfaceless, no
// surface at all; frames stay in the renderer's framebuffer for read-back.
#include "gl/extensions.h"
#include "platform/offscreen_platforms.h"

#include "platform/egl_context.h"
#include "platform/offscreen_platform.h"

namespace hatchlight::platform {

std::unique_ptr<DisplayPlatform> open_surfaceless_platform(const DisplaySettings& settings) {
  if (!gl::has_extension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS),
                         "EGL_MESA_platform_surfaceless")) {
    throw PlatformError("EGL client lacks EGL_MESA_platform_surfaceless");
  }
  return std::make_unique<OffscreenPlatform>(
      "surfaceless", get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY),
      settings);
}

}  // namespace hatchlight::platform
