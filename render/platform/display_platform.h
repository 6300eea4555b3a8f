#pragma once
// Where frames go: a kiosk screen (kms), or nowhere but an offscreen framebuffer
// (surfaceless, device). The renderer draws into its own FBO and hands it over here.
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "gl/gl.h"

namespace hatchlight::platform {

class PlatformError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class PlatformKind { Auto, Kms, Surfaceless, Device };

PlatformKind parse_platform_kind(std::string_view name);  // throws PlatformError

struct OffscreenSize {
  int width_px = 1280;
  int height_px = 720;
};

class DisplayPlatform {
 public:
  virtual ~DisplayPlatform() = default;
  virtual std::string_view name() const = 0;
  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
  // Shows the frame held in `source` (an FBO of width_px × height_px). Offscreen
  // platforms keep it where it is.
  virtual void present(GLuint source_framebuffer) = 0;
  // A descriptor to poll for the platform's own events (page-flip completion), or -1.
  virtual int event_fd() const { return -1; }
  virtual void handle_events() {}
  // False while a page flip is still in flight: one flip at a time.
  virtual bool ready_for_frame() const { return true; }
  // Closed hours: the screen off (kms: DPMS, or one black frame where the connector has no
  // DPMS property), or on again (the caller then presents the current frame). Call it only
  // when ready_for_frame(). Offscreen platforms have no screen to switch.
  virtual void set_power(bool /*on*/) {}
};

// Opens the platform and makes a GLES 3 context current on this thread.
// Auto picks kms when a connected display exists, else surfaceless.
std::unique_ptr<DisplayPlatform> open_platform(PlatformKind kind, OffscreenSize offscreen);

}  // namespace hatchlight::platform
