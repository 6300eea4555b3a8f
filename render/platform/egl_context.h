#pragma once
// The EGL steps every platform shares: initialise a display, pick a GLES 3 config,
// create and bind a context.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string_view>

namespace hatchlight::platform {

// Owns an initialised EGLDisplay and a current GLES 3 context; terminates on destruction.
class EglContext {
 public:
  // `native_visual` (for GBM: the gbm format) is matched when non-zero.
  EglContext(EGLDisplay display, EGLint surface_type, EGLint native_visual);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  EGLDisplay display() const { return display_; }
  EGLConfig config() const { return config_; }
  EGLContext context() const { return context_; }
  // Binds the context with `surface` (EGL_NO_SURFACE needs EGL_KHR_surfaceless_context).
  void make_current(EGLSurface surface);

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLConfig config_ = nullptr;
  EGLContext context_ = EGL_NO_CONTEXT;
};

// eglGetPlatformDisplayEXT, looked up once; throws when the client lacks it.
EGLDisplay get_platform_display(EGLenum platform, void* native_display);

}  // namespace hatchlight::platform
