#pragma once
// The device tables of inputd.toml: which GPIO knobs, HID controllers and evdev devices the
// daemon opens, and which input names their controls produce (the [input.NAME] bindings then
// map those names to keys). Pure: text in, plain values or an error naming file, line and key.
//
//   [gpio.NAME]   chip = "gpiochip0"  a = 17  b = 27  (sw = 22  button = "button0")
//                 steps_per_detent = 4 (1, 2 or 4)  acceleration = false
//                 turns drive input NAME; the switch drives `button`
//   [hid.NAME]    vid = 0x045e  pid = 0x091b   (both or neither; neither: any controller
//                 that reports one of the usages)
//                 usages = { dial = "knob0", "button.1" = "button0", x = "slider0" }
//   [evdev.NAME]  name = "Griffin PowerMate" and/or vid = 0x077d  pid = 0x0410
//                 turn = "knob0" (REL_DIAL, REL_WHEEL or REL_X)  button = "button0" (any key)
//                 grab = true
//   [osc]         enabled = true  bind = "127.0.0.1"  port = 9000  allow = ["127.0.0.1"]
//                 show control over OSC (osc/osc_settings.h); not a device list
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/util/result.h"
#include "gpio/gpiod_encoder_lines.h"
#include "hid/report_descriptor.h"
#include "mapping/source_error.h"
#include "osc/osc_settings.h"

namespace hatchlight::inputd {

struct GpioKnobDevice {
  std::string name = {};  // the table's NAME, also the input its turns drive
  int line = 0;           // of the table, for messages
  gpio::EncoderPins pins = {};
  std::string button_input = {};  // empty without `sw`
  int steps_per_detent = 4;
  bool acceleration = false;
};

struct HidUsageInput {
  hid::ExtendedUsage usage = 0;
  std::string input = {};
};

struct HidControllerDevice {
  std::string name = {};
  int line = 0;
  std::optional<std::uint16_t> vendor_id = {};  // with product_id: only this controller
  std::optional<std::uint16_t> product_id = {};
  std::vector<HidUsageInput> usages = {};
};

struct EvdevInputDevice {
  std::string name = {};
  int line = 0;
  std::string device_name = {};  // EVIOCGNAME must equal it; empty: any name
  std::optional<std::uint16_t> vendor_id = {};
  std::optional<std::uint16_t> product_id = {};
  std::string turn_input = {};
  std::string button_input = {};
  bool grab = true;
};

struct DeviceConfig {
  std::vector<GpioKnobDevice> gpio = {};
  std::vector<HidControllerDevice> hid = {};
  std::vector<EvdevInputDevice> evdev = {};
  osc::OscSettings osc = {};
  // No device tables ([osc] is not one).
  bool empty() const { return gpio.empty() && hid.empty() && evdev.empty(); }
};

// `file` is used in messages only; [input.*] tables are the mapping's and skipped here.
control::Result<DeviceConfig, mapping::SourceError> parse_device_config(std::string_view toml_text,
                                                                        const std::string& file);
control::Result<DeviceConfig, mapping::SourceError> load_device_config(const std::string& path);

}  // namespace hatchlight::inputd
