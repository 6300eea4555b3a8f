#pragma once
// Where frames go: a kiosk screen (kms), or nowhere but an offscreen framebuffer
// (surfaceless, device). The renderer draws the picture into its own FBO and hands it over
// here; the platform turns it onto the screen (platform/display_transform.h).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gl/gl.h"
#include "platform/display_transform.h"
#include "platform/platform_error.h"

namespace hatchlight::platform {

enum class PlatformKind { Auto, Kms, Surfaceless, Device };

PlatformKind parse_platform_kind(std::string_view name);  // throws PlatformError

struct OffscreenSize {
  int width_px = 1280;
  int height_px = 720;
};

// What hatchlight.toml's [display] and the command line ask of the screen.
struct DisplaySettings {
  OffscreenSize offscreen;  // the offscreen platforms' scan-out
  std::string connector;    // kms: "HDMI-A-1"; empty: the first connected
  std::string mode;         // kms: "1920x1080@60"; empty: the connector's preferred mode
  DisplayTransform transform;
};

// The renderer's finished picture: its framebuffer and the colour texture attached to it.
struct Picture {
  GLuint framebuffer = 0;
  GLuint texture = 0;
};

class DisplayPlatform {
 public:
  virtual ~DisplayPlatform() = default;
  virtual std::string_view name() const = 0;
  // The scan-out: the connector's mode, or the offscreen size.
  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
  // What the renderer draws (the scan-out's sides swapped for rotation 90 and 270, unless a
  // KMS plane turns a framebuffer of the mode's size).
  virtual PixelSize picture_size() const = 0;
  // For the log and `ctl status`: "HDMI-A-1" and "1920x1080@60"; offscreen: "offscreen", "WxH".
  virtual std::string connector_name() const { return "offscreen"; }
  virtual std::string mode_name() const;
  virtual const DisplayTransform& transform() const = 0;
  // Shows the picture (picture_size()), turned as transform() says. Offscreen platforms keep
  // it for read_shown_rgba().
  virtual void present(const Picture& picture) = 0;
  // What the screen shows of the picture last presented, width_px × height_px, rows bottom to
  // top: a screenshot, `render`'s frames.
  virtual std::vector<std::uint8_t> read_shown_rgba(const Picture& picture) const = 0;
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
std::unique_ptr<DisplayPlatform> open_platform(PlatformKind kind, const DisplaySettings& settings);

}  // namespace hatchlight::platform
