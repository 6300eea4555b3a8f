#include "platform/display_choice.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <utility>

#include <spdlog/fmt/fmt.h>

#include "platform/platform_error.h"

namespace hatchlight::platform {
namespace {

// The kernel's drm_connector_enum_list, indexed by DRM_MODE_CONNECTOR_* (drm_mode.h).
constexpr std::array<std::string_view, 21> kConnectorTypeNames{
    "Unknown", "VGA",       "DVI-I", "DVI-D", "DVI-A",     "Composite", "SVIDEO",
    "LVDS",    "Component", "DIN",   "DP",    "HDMI-A",    "HDMI-B",    "TV",
    "eDP",     "Virtual",   "DSI",   "DPI",   "Writeback", "SPI",       "USB"};

// The largest side a mode request may name: DRM's own modes stay below it (8K is 7680).
constexpr int kMaxModeSidePx = 16384;
// Above any panel's rate (the fastest are 500 Hz): a larger number is a typo, refused.
constexpr int kMaxRefreshHz = 1000;

// A whole number in [1, max] at the front of `text`, which is advanced past it.
std::optional<int> leading_number(std::string_view& text, int max) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end == text.data() || value < 1 || value > max) return std::nullopt;
  text.remove_prefix(std::size_t(end - text.data()));
  return value;
}

bool matches(const ModeInfo& mode, const ModeRequest& request) {
  return mode.width_px == request.width_px && mode.height_px == request.height_px &&
         mode.interlaced == request.interlaced &&
         (!request.refresh_hz || mode.refresh_hz == *request.refresh_hz);
}

// "1920x1080@60 (preferred), 1280x720@60": each name once (60 and 59.94 Hz are both @60), in
// the kernel's order.
std::string list_modes(const std::vector<ModeInfo>& modes) {
  std::vector<std::pair<std::string, bool>> names;  // name, preferred
  for (const ModeInfo& mode : modes) {
    std::string name = mode_name(mode);
    const auto seen = std::find_if(names.begin(), names.end(),
                                   [&](const auto& entry) { return entry.first == name; });
    if (seen != names.end()) {
      seen->second = seen->second || mode.preferred;
    } else {
      names.emplace_back(std::move(name), mode.preferred);
    }
  }
  std::string listed;
  for (const auto& [name, preferred] : names) {
    listed += (listed.empty() ? "" : ", ") + name + (preferred ? " (preferred)" : "");
  }
  return listed.empty() ? "none" : listed;
}

std::string list_connectors(const std::vector<ConnectorInfo>& connectors) {
  std::string listed;
  for (const ConnectorInfo& connector : connectors) {
    listed += (listed.empty() ? "" : ", ") + connector.name +
              (connector.connected ? " (connected)" : " (disconnected)");
  }
  return listed.empty() ? "none" : listed;
}

std::size_t choose_mode(const ConnectorInfo& connector, std::string_view text) {
  const std::vector<ModeInfo>& modes = connector.modes;
  if (text.empty()) {
    const auto preferred =
        std::find_if(modes.begin(), modes.end(), [](const ModeInfo& m) { return m.preferred; });
    return preferred != modes.end() ? std::size_t(preferred - modes.begin()) : 0;
  }
  const std::optional<ModeRequest> request = parse_mode_request(text);
  if (!request) {
    throw PlatformError(fmt::format("display.mode: '{}' is not {}", text, kModeSyntax));
  }
  // Among the modes that match: the preferred one, else the highest rate, else the first listed
  // (two timings of one rate, e.g. 60 and 59.94 Hz, both round to 60: the kernel lists the
  // faster clock first).
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (!matches(modes[i], *request)) continue;
    if (!best || (modes[i].preferred && !modes[*best].preferred) ||
        (!modes[*best].preferred && modes[i].refresh_hz > modes[*best].refresh_hz)) {
      best = i;
    }
  }
  if (!best) {
    throw PlatformError(fmt::format("display.mode: {} has no mode {}; it has {}", connector.name,
                                    text, list_modes(modes)));
  }
  return *best;
}

}  // namespace

std::string connector_name(std::uint32_t type, std::uint32_t type_id) {
  if (type < kConnectorTypeNames.size()) {
    return fmt::format("{}-{}", kConnectorTypeNames[type], type_id);
  }
  return fmt::format("Unknown{}-{}", type, type_id);
}

std::string mode_name(const ModeInfo& mode) {
  return fmt::format("{}x{}{}@{}", mode.width_px, mode.height_px, mode.interlaced ? "i" : "",
                     mode.refresh_hz);
}

std::optional<ModeRequest> parse_mode_request(std::string_view text) {
  ModeRequest request;
  const std::optional<int> width = leading_number(text, kMaxModeSidePx);
  if (!width || text.empty() || text.front() != 'x') return std::nullopt;
  text.remove_prefix(1);
  const std::optional<int> height = leading_number(text, kMaxModeSidePx);
  if (!height) return std::nullopt;
  request.width_px = *width;
  request.height_px = *height;
  if (!text.empty() && text.front() == 'i') {
    request.interlaced = true;
    text.remove_prefix(1);
  }
  if (!text.empty() && text.front() == '@') {
    text.remove_prefix(1);
    request.refresh_hz = leading_number(text, kMaxRefreshHz);
    if (!request.refresh_hz) return std::nullopt;
  }
  if (!text.empty()) return std::nullopt;
  return request;
}

DisplayChoice choose_display(const std::vector<ConnectorInfo>& connectors,
                             std::string_view connector, std::string_view mode) {
  std::optional<std::size_t> chosen;
  if (connector.empty()) {
    const auto first = std::find_if(connectors.begin(), connectors.end(),
                                    [](const auto& c) { return c.connected && !c.modes.empty(); });
    if (first == connectors.end()) {
      throw PlatformError(
          fmt::format("kms: no connected display (connectors: {})", list_connectors(connectors)));
    }
    chosen = std::size_t(first - connectors.begin());
  } else {
    const auto named = std::find_if(connectors.begin(), connectors.end(),
                                    [&](const auto& c) { return c.name == connector; });
    if (named == connectors.end()) {
      throw PlatformError(fmt::format("display.connector: no connector {}; there are {}", connector,
                                      list_connectors(connectors)));
    }
    if (!named->connected || named->modes.empty()) {
      throw PlatformError(fmt::format(
          "display.connector: {} is {}; the connectors are {}", connector,
          named->connected ? "connected but lists no mode" : "not connected (no display on it)",
          list_connectors(connectors)));
    }
    chosen = std::size_t(named - connectors.begin());
  }
  return {*chosen, choose_mode(connectors[*chosen], mode)};
}

}  // namespace hatchlight::platform
