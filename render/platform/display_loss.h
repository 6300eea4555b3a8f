#pragma once
// The display or the GL context went away under a running kiosk: a GPU reset (EGL or GL
// reports the context lost) or an unplugged screen (the swap or page flip fails). The drivers
// we run on cannot recover a lost context in-process, so the kiosk exits non-zero and systemd
// (Restart=on-failure) starts it afresh, which picks the connector and mode again.
#include <string_view>

#include "platform/display_platform.h"

namespace hatchlight::platform {

class DisplayLost : public PlatformError {
 public:
  using PlatformError::PlatformError;
};

// After a frame was presented: throws DisplayLost when `swap_ok` is false or GL reports the
// context lost; logs any other GL error once. HATCHLIGHT_FAULT_DISPLAY_LOST_AFTER=N simulates
// the loss at the Nth frame presented (fault tests).
void check_presented(std::string_view platform, bool swap_ok);

}  // namespace hatchlight::platform
