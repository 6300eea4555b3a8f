#include "platform/egl_context.h"

#include <string>
#include <vector>

#include "gl/extensions.h"
#include "platform/display_platform.h"

namespace hatchlight::platform {

EGLDisplay get_platform_display(EGLenum platform, void* native_display) {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!gl::has_extension(client_extensions, "EGL_EXT_platform_base")) {
    throw PlatformError("EGL client lacks EGL_EXT_platform_base");
  }
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display == nullptr) throw PlatformError("eglGetPlatformDisplayEXT not found");
  EGLDisplay display = get_display(platform, native_display, nullptr);
  if (display == EGL_NO_DISPLAY) throw PlatformError("eglGetPlatformDisplayEXT failed");
  return display;
}

EglContext::EglContext(EGLDisplay display, EGLint surface_type, EGLint native_visual)
    : display_(display) {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) throw PlatformError("eglInitialize failed");
  if (!eglBindAPI(EGL_OPENGL_ES_API)) {
    eglTerminate(display_);
    throw PlatformError("eglBindAPI(EGL_OPENGL_ES_API) failed");
  }
  // 8-bit stencil: the shadow-volume technique counts in it.
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_ES3_BIT,
                                      EGL_SURFACE_TYPE,
                                      surface_type,
                                      EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_DEPTH_SIZE,
                                      24,
                                      EGL_STENCIL_SIZE,
                                      8,
                                      EGL_NONE};
  EGLint count = 0;
  eglChooseConfig(display_, config_attributes, nullptr, 0, &count);
  std::vector<EGLConfig> configs(static_cast<size_t>(count));
  eglChooseConfig(display_, config_attributes, configs.data(), count, &count);
  for (EGLConfig candidate : configs) {
    EGLint visual = 0;
    eglGetConfigAttrib(display_, candidate, EGL_NATIVE_VISUAL_ID, &visual);
    if (native_visual == 0 || visual == native_visual) {
      config_ = candidate;
      break;
    }
  }
  if (config_ == nullptr) {
    eglTerminate(display_);
    throw PlatformError("no EGL config with GLES 3, RGB8, depth 24 and stencil 8");
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
  context_ = eglCreateContext(display_, config_, EGL_NO_CONTEXT, context_attributes);
  if (context_ == EGL_NO_CONTEXT) {
    eglTerminate(display_);
    throw PlatformError("eglCreateContext for GLES 3 failed");
  }
}

void EglContext::make_current(EGLSurface surface) {
  if (surface == EGL_NO_SURFACE &&
      !gl::has_extension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    throw PlatformError("EGL display lacks EGL_KHR_surfaceless_context");
  }
  if (!eglMakeCurrent(display_, surface, surface, context_)) {
    throw PlatformError("eglMakeCurrent failed");
  }
}

EglContext::~EglContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

}  // namespace hatchlight::platform
