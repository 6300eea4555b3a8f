#pragma once
// A platform with no screen: a surfaceless GLES 3 context on an EGL display; frames stay in
// the renderer's framebuffer for read-back. The surfaceless and device paths differ only in
// how they get their EGLDisplay.
#include "platform/display_loss.h"
#include "platform/display_platform.h"
#include "platform/egl_context.h"

namespace hatchlight::platform {

class OffscreenPlatform final : public DisplayPlatform {
 public:
  OffscreenPlatform(std::string_view name, EGLDisplay display, OffscreenSize size)
      : name_(name), size_(size), egl_(display, EGL_PBUFFER_BIT, 0) {
    egl_.make_current(EGL_NO_SURFACE);
  }
  std::string_view name() const override { return name_; }
  int width_px() const override { return size_.width_px; }
  int height_px() const override { return size_.height_px; }
  void present(GLuint) override { check_presented(name_, true); }

 private:
  std::string_view name_;
  OffscreenSize size_;
  EglContext egl_;
};

}  // namespace hatchlight::platform
