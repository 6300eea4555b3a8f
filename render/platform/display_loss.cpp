#include "platform/display_loss.h"

#include <cstdlib>
#include <string>

#include <EGL/egl.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "gl/gl.h"

namespace hatchlight::platform {

namespace {

constexpr GLenum kGlContextLost = 0x0507;  // GL_CONTEXT_LOST (GLES 3.2, KHR_robustness)

long injected_loss_frame() {
  const char* after = std::getenv("HATCHLIGHT_FAULT_DISPLAY_LOST_AFTER");
  return after == nullptr ? 0 : std::strtol(after, nullptr, 10);
}

}  // namespace

void check_presented(std::string_view platform, bool swap_ok) {
  static const long loss_frame = injected_loss_frame();
  static long presented = 0;
  static bool reported_gl_error = false;
  ++presented;
  if (!swap_ok) {
    const EGLint egl_error = eglGetError();
    throw DisplayLost(fmt::format("{}: presenting failed (EGL error 0x{:04x}{})", platform,
                                  egl_error,
                                  egl_error == EGL_CONTEXT_LOST ? ", context lost" : ""));
  }
  const GLenum gl_error = glGetError();
  if (gl_error == kGlContextLost) throw DisplayLost(fmt::format("{}: GL context lost", platform));
  if (gl_error != GL_NO_ERROR && !reported_gl_error) {
    spdlog::warn("{}: GL error 0x{:04x} by frame {} (reported once)", platform, gl_error,
                 presented);
    reported_gl_error = true;
  }
  if (loss_frame > 0 && presented >= loss_frame) {
    throw DisplayLost(fmt::format(
        "{}: display lost at frame {} (HATCHLIGHT_FAULT_DISPLAY_LOST_AFTER)", platform, presented));
  }
}

}  // namespace hatchlight::platform
