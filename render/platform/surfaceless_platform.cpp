// Headless rendering on Mesa (llvmpipe in CI): EGL_MESA_platform_surfaceless, no
// surface at all; frames stay in the renderer's framebuffer for read-back.
#include "platform/offscreen_platforms.h"

#include "platform/egl_context.h"

namespace hatchlight::platform {
namespace {

class SurfacelessPlatform final : public DisplayPlatform {
 public:
  explicit SurfacelessPlatform(OffscreenSize size)
      : size_(size),
        egl_(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY),
             EGL_PBUFFER_BIT, 0) {
    egl_.make_current(EGL_NO_SURFACE);
  }
  std::string_view name() const override { return "surfaceless"; }
  int width_px() const override { return size_.width_px; }
  int height_px() const override { return size_.height_px; }
  void present(GLuint) override {}

 private:
  OffscreenSize size_;
  EglContext egl_;
};

}  // namespace

std::unique_ptr<DisplayPlatform> open_surfaceless_platform(OffscreenSize size) {
  if (!has_extension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS),
                     "EGL_MESA_platform_surfaceless")) {
    throw PlatformError("EGL client lacks EGL_MESA_platform_surfaceless");
  }
  return std::make_unique<SurfacelessPlatform>(size);
}

}  // namespace hatchlight::platform
