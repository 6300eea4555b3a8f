#pragma once
// Which connector and mode the kiosk shows on: pure, on plain lists of what libdrm reports, so
// it is tested on recorded lists without a DRM device. Names are the kernel's (as modetest and
// /sys/class/drm show them): the connector type's name, "-", its type id ("HDMI-A-1").
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hatchlight::platform {

struct ModeInfo {
  int width_px = 0;
  int height_px = 0;
  int refresh_hz = 0;  // as the kernel rounds it (drmModeModeInfo::vrefresh)
  bool interlaced = false;
  bool preferred = false;
};

struct ConnectorInfo {
  std::string name;  // "HDMI-A-1"
  bool connected = false;
  std::vector<ModeInfo> modes;  // in the kernel's order
};

// The kernel's name for a connector (drm_connector_enum_list): "HDMI-A-1", "DSI-1"; a type the
// table lacks is "Unknown<type>-<id>".
std::string connector_name(std::uint32_t type, std::uint32_t type_id);

// "1920x1080@60", "1920x1080i@60" (interlaced).
std::string mode_name(const ModeInfo& mode);

// `mode = "1920x1080"`, `"1920x1080@60"` or `"1920x1080i@60"`; nullopt when it is none of these.
struct ModeRequest {
  int width_px = 0;
  int height_px = 0;
  std::optional<int> refresh_hz;  // absent: the preferred mode of that size, else its highest rate
  bool interlaced = false;
};
std::optional<ModeRequest> parse_mode_request(std::string_view text);
inline constexpr std::string_view kModeSyntax =
    "WIDTHxHEIGHT or WIDTHxHEIGHT@HZ, e.g. \"1920x1080@60\" (an i after the height: interlaced)";

struct DisplayChoice {
  std::size_t connector = 0;  // index into the list
  std::size_t mode = 0;       // index into its modes
};

// `connector`: empty for the first connected one with a mode. `mode`: empty for its preferred
// mode (the first if none is marked). Throws PlatformError naming the field and listing what
// there is: "display.mode: HDMI-A-1 has no mode 1280x1024@75; it has 1920x1080@60 (preferred),
// 1280x720@60".
DisplayChoice choose_display(const std::vector<ConnectorInfo>& connectors,
                             std::string_view connector, std::string_view mode);

}  // namespace hatchlight::platform
