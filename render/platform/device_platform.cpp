// GPUs with no display (servers): EGL_EXT_platform_device, pick the first device
// that is not a software rasteriser when there is one, render offscreen.
#include <vector>

#include "gl/extensions.h"
#include "platform/egl_context.h"
#include "platform/offscreen_platform.h"
#include "platform/offscreen_platforms.h"

namespace hatchlight::platform {
namespace {

EGLDisplay open_device_display() {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!gl::has_extension(client_extensions, "EGL_EXT_platform_device")) {
    throw PlatformError("EGL client lacks EGL_EXT_platform_device");
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (query_devices == nullptr || query_device_string == nullptr) {
    throw PlatformError("eglQueryDevicesEXT / eglQueryDeviceStringEXT not found");
  }
  EGLint count = 0;
  query_devices(0, nullptr, &count);
  if (count == 0) throw PlatformError("EGL reports no devices");
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  query_devices(count, devices.data(), &count);
  EGLDeviceEXT chosen = devices[0];
  for (EGLDeviceEXT device : devices) {
    const char* extensions = query_device_string(device, EGL_EXTENSIONS);
    if (!gl::has_extension(extensions, "EGL_MESA_device_software")) {
      chosen = device;
      break;
    }
  }
  return get_platform_display(EGL_PLATFORM_DEVICE_EXT, chosen);
}

}  // namespace

std::unique_ptr<DisplayPlatform> open_device_platform(const DisplaySettings& settings) {
  return std::make_unique<OffscreenPlatform>("device", open_device_display(), settings);
}

}  // namespace hatchlight::platform
