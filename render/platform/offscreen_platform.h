#pragma once
// A platform with no screen: a surfaceless GLES 3 context on an EGL display; frames stay in
// a framebuffer for read-back. The surfaceless and device paths differ only in how they get
// their EGLDisplay. A rotation or mirror is drawn by the last pass into a scan-out framebuffer
// of its own, so `render` writes what a connector of this size would show.
#include <optional>

#include "gl/colour_target.h"
#include "gl/read_pixels.h"
#include "platform/display_loss.h"
#include "platform/display_platform.h"
#include "platform/display_transform_pass.h"
#include "platform/egl_context.h"

namespace hatchlight::platform {

class OffscreenPlatform final : public DisplayPlatform {
 public:
  OffscreenPlatform(std::string_view name, EGLDisplay display, const DisplaySettings& settings)
      : name_(name),
        size_(settings.offscreen),
        transform_(settings.transform),
        egl_(display, EGL_PBUFFER_BIT, 0) {
    egl_.make_current(EGL_NO_SURFACE);
    if (!transform_.identity()) {
      pass_.emplace(transform_, PixelSize{size_.width_px, size_.height_px});
      shown_ = gl::ColourTarget::create(GL_RGBA8, size_.width_px, size_.height_px, GL_NEAREST,
                                        "scan-out");
    }
  }
  std::string_view name() const override { return name_; }
  int width_px() const override { return size_.width_px; }
  int height_px() const override { return size_.height_px; }
  PixelSize picture_size() const override {
    return platform::picture_size({size_.width_px, size_.height_px}, transform_);
  }
  const DisplayTransform& transform() const override { return transform_; }
  void present(const Picture& picture) override {
    if (pass_) pass_->draw(picture.texture, shown_->framebuffer.get());
    check_presented(name_, true);
  }
  std::vector<std::uint8_t> read_shown_rgba(const Picture& picture) const override {
    return gl::read_rgba<std::uint8_t>(shown_ ? shown_->framebuffer.get() : picture.framebuffer,
                                       size_.width_px, size_.height_px, GL_RGBA, GL_UNSIGNED_BYTE);
  }

 private:
  std::string_view name_;
  OffscreenSize size_;
  DisplayTransform transform_;
  EglContext egl_;
  std::optional<DisplayTransformPass> pass_;  // none for the identity
  std::optional<gl::ColourTarget> shown_;     // what the pass drew
};

}  // namespace hatchlight::platform
