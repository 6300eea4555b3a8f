// Connector and mode choice on lists recorded from real cards (modetest -c): a Raspberry Pi 4
// (vc4: two HDMI ports and a writeback connector) with a 1080p monitor on one port.
#include "platform/display_choice.h"

#include <gtest/gtest.h>

#include "platform/platform_error.h"

namespace hatchlight::platform {
namespace {

// A 1080p monitor's EDID modes as vc4 lists them: preferred first, then by size, rate, clock;
// 1920x1080@60 twice (148.5 and 148.35 MHz, 60 and 59.94 Hz), interlaced modes among them.
std::vector<ModeInfo> monitor_modes() {
  return {{1920, 1080, 60, false, true},  {1920, 1080, 60, false, false},
          {1920, 1080, 50, false, false}, {1920, 1080, 60, true, false},
          {1920, 1080, 50, true, false},  {1680, 1050, 60, false, false},
          {1280, 1024, 60, false, false}, {1280, 1024, 75, false, false},
          {1280, 720, 60, false, false},  {1280, 720, 50, false, false},
          {1024, 768, 60, false, false},  {720, 576, 50, false, false},
          {640, 480, 60, false, false}};
}

// Pi 4: the monitor on HDMI-A-1 (the port by the USB-C socket), nothing on HDMI-A-2.
std::vector<ConnectorInfo> pi4_first_port() {
  return {{"HDMI-A-1", true, monitor_modes()}, {"HDMI-A-2", false, {}}, {"Writeback-1", false, {}}};
}

// The same Pi with the monitor moved to the second port.
std::vector<ConnectorInfo> pi4_second_port() {
  return {{"HDMI-A-1", false, {}}, {"HDMI-A-2", true, monitor_modes()}, {"Writeback-1", false, {}}};
}

std::string error_of(const std::vector<ConnectorInfo>& connectors, std::string_view connector,
                     std::string_view mode) {
  try {
    choose_display(connectors, connector, mode);
  } catch (const PlatformError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(ConnectorName, IsTheKernels) {
  EXPECT_EQ(connector_name(11, 1), "HDMI-A-1");  // DRM_MODE_CONNECTOR_HDMIA
  EXPECT_EQ(connector_name(11, 2), "HDMI-A-2");
  EXPECT_EQ(connector_name(10, 3), "DP-3");
  EXPECT_EQ(connector_name(14, 1), "eDP-1");
  EXPECT_EQ(connector_name(16, 1), "DSI-1");
  EXPECT_EQ(connector_name(5, 1), "Composite-1");
  EXPECT_EQ(connector_name(18, 1), "Writeback-1");
  EXPECT_EQ(connector_name(20, 1), "USB-1");
  EXPECT_EQ(connector_name(99, 1), "Unknown99-1");
}

TEST(ModeName, IsSizeInterlaceAndRate) {
  EXPECT_EQ(mode_name({1920, 1080, 60, false, true}), "1920x1080@60");
  EXPECT_EQ(mode_name({1920, 1080, 50, true, false}), "1920x1080i@50");
}

TEST(ModeRequest, ParsesSizeRateAndInterlace) {
  const std::optional<ModeRequest> sized = parse_mode_request("1280x720");
  ASSERT_TRUE(sized);
  EXPECT_EQ(sized->width_px, 1280);
  EXPECT_EQ(sized->height_px, 720);
  EXPECT_FALSE(sized->refresh_hz);
  EXPECT_FALSE(sized->interlaced);
  const std::optional<ModeRequest> full = parse_mode_request("1920x1080i@50");
  ASSERT_TRUE(full);
  EXPECT_EQ(full->refresh_hz, 50);
  EXPECT_TRUE(full->interlaced);
  for (const char* bad :
       {"", "1920", "1920x", "x1080", "1920x1080@", "1920x1080@60Hz", "0x1080", "-1x1080",
        "1920X1080", " 1920x1080", "1920x1080@0", "99999x1080", "1920x1080p@60"}) {
    EXPECT_FALSE(parse_mode_request(bad)) << bad;
  }
}

TEST(DisplayChoice, DefaultIsTheFirstConnectedAndItsPreferredMode) {
  const DisplayChoice first = choose_display(pi4_first_port(), "", "");
  EXPECT_EQ(first.connector, 0u);
  EXPECT_EQ(first.mode, 0u);
  const DisplayChoice second = choose_display(pi4_second_port(), "", "");
  EXPECT_EQ(second.connector, 1u);
  EXPECT_EQ(second.mode, 0u);
}

TEST(DisplayChoice, WithoutAPreferredModeTheFirstListed) {
  std::vector<ConnectorInfo> connectors = pi4_first_port();
  connectors[0].modes[0].preferred = false;
  std::swap(connectors[0].modes[0], connectors[0].modes[8]);  // 1280x720@60 listed first
  EXPECT_EQ(choose_display(connectors, "", "").mode, 0u);
  EXPECT_EQ(choose_display(connectors, "", "1920x1080@60").mode, 1u);  // the first of two @60
}

TEST(DisplayChoice, ANamedConnectorAndMode) {
  EXPECT_EQ(choose_display(pi4_second_port(), "HDMI-A-2", "").connector, 1u);
  const std::vector<ConnectorInfo> pi = pi4_first_port();
  // Of the two 1920x1080@60 timings, the preferred one; of 1080i, the interlaced one.
  EXPECT_EQ(choose_display(pi, "HDMI-A-1", "1920x1080@60").mode, 0u);
  EXPECT_EQ(choose_display(pi, "HDMI-A-1", "1920x1080").mode, 0u);
  EXPECT_EQ(choose_display(pi, "HDMI-A-1", "1920x1080@50").mode, 2u);
  EXPECT_EQ(choose_display(pi, "HDMI-A-1", "1920x1080i@60").mode, 3u);
  EXPECT_EQ(choose_display(pi, "", "1920x1080i").mode, 3u);
  // No rate: the highest of that size.
  EXPECT_EQ(choose_display(pi, "", "1280x1024").mode, 7u);
  EXPECT_EQ(choose_display(pi, "", "1280x720").mode, 8u);
  EXPECT_EQ(choose_display(pi, "", "1280x720@50").mode, 9u);
}

TEST(DisplayChoice, AModeTheConnectorLacksListsTheModesItHas) {
  EXPECT_EQ(error_of(pi4_first_port(), "HDMI-A-1", "2560x1440@60"),
            "display.mode: HDMI-A-1 has no mode 2560x1440@60; it has 1920x1080@60 (preferred), "
            "1920x1080@50, 1920x1080i@60, 1920x1080i@50, 1680x1050@60, 1280x1024@60, "
            "1280x1024@75, 1280x720@60, 1280x720@50, 1024x768@60, 720x576@50, 640x480@60");
  EXPECT_EQ(error_of(pi4_first_port(), "", "1280x720@75").substr(0, 45),
            "display.mode: HDMI-A-1 has no mode 1280x720@7");
  EXPECT_EQ(error_of(pi4_first_port(), "", "1920x1080@"),
            std::string("display.mode: '1920x1080@' is not ") + std::string(kModeSyntax));
}

TEST(DisplayChoice, AnUnknownOrDisconnectedConnectorIsNamedWithTheOthers) {
  EXPECT_EQ(error_of(pi4_first_port(), "HDMI-A-3", ""),
            "display.connector: no connector HDMI-A-3; there are HDMI-A-1 (connected), HDMI-A-2 "
            "(disconnected), Writeback-1 (disconnected)");
  EXPECT_EQ(error_of(pi4_first_port(), "HDMI-A-2", ""),
            "display.connector: HDMI-A-2 is not connected (no display on it); the connectors "
            "are HDMI-A-1 (connected), HDMI-A-2 (disconnected), Writeback-1 (disconnected)");
  std::vector<ConnectorInfo> nothing = pi4_first_port();
  nothing[0].connected = false;
  EXPECT_EQ(error_of(nothing, "", ""),
            "kms: no connected display (connectors: HDMI-A-1 (disconnected), HDMI-A-2 "
            "(disconnected), Writeback-1 (disconnected))");
  EXPECT_EQ(error_of({}, "", ""), "kms: no connected display (connectors: none)");
}

}  // namespace
}  // namespace hatchlight::platform
