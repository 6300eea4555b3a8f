// The device tables of inputd.toml: the shipped file, and errors naming file, line and key.
#include <gtest/gtest.h>

#include "hid/hid_usage_name.h"
#include "inputd/device_config.h"
#include "mapping/mapping.h"

namespace hatchlight::inputd {
namespace {

TEST(DeviceConfig, ShippedConfigHasAKnobAUsageDefaultAndAPowerMate) {
  auto config = load_device_config(HATCHLIGHT_SOURCE_DIR "/config/inputd.toml");
  ASSERT_TRUE(config.ok()) << config.error().describe();
  ASSERT_EQ(config.value().gpio.size(), 1u);
  const GpioKnobDevice& knob = config.value().gpio[0];
  EXPECT_EQ(knob.name, "knob0");
  EXPECT_EQ(knob.pins.a, 17u);
  EXPECT_EQ(knob.pins.b, 27u);
  EXPECT_EQ(knob.pins.sw, 22u);
  EXPECT_EQ(knob.button_input, "button0");
  ASSERT_EQ(config.value().hid.size(), 1u);
  EXPECT_FALSE(config.value().hid[0].vendor_id) << "the usage-based default takes any controller";
  ASSERT_EQ(config.value().evdev.size(), 2u);
  EXPECT_EQ(config.value().evdev[0].device_name, "Griffin PowerMate");
  // The mapping reads the same file and skips the device tables.
  auto mapping = mapping::Mapping::load(HATCHLIGHT_SOURCE_DIR "/config/inputd.toml");
  EXPECT_TRUE(mapping.ok()) << mapping.error().describe();
}

TEST(DeviceConfig, HidByIdsWithUsageNames) {
  auto config = parse_device_config(R"(
[hid.dial]
vid = 0x045e
pid = 0x091b
usages = { dial = "knob0", "button.1" = "button0", "0x000c:0x00e9" = "volume" }
)",
                                    "t.toml");
  ASSERT_TRUE(config.ok()) << config.error().describe();
  const HidControllerDevice& dial = config.value().hid.at(0);
  EXPECT_EQ(dial.vendor_id, 0x045e);
  EXPECT_EQ(dial.product_id, 0x091b);
  ASSERT_EQ(dial.usages.size(), 3u);
  auto input_of = [&](hid::ExtendedUsage usage) {
    for (const HidUsageInput& entry : dial.usages)
      if (entry.usage == usage) return entry.input;
    return std::string("(none)");
  };
  EXPECT_EQ(input_of(hid::extended_usage(0x01, 0x37)), "knob0");
  EXPECT_EQ(input_of(hid::extended_usage(0x09, 1)), "button0");
  EXPECT_EQ(input_of(hid::extended_usage(0x0c, 0xe9)), "volume");
}

TEST(UsageName, RoundTripsAndRejects) {
  for (const char* name :
       {"x", "y", "z", "rx", "ry", "rz", "slider", "dial", "wheel", "button.12", "0x000c:0x00e9"}) {
    const auto usage = hid::parse_usage_name(name);
    ASSERT_TRUE(usage) << name;
    EXPECT_EQ(hid::usage_name(*usage), name);
  }
  for (const char* name :
       {"", "knob", "button.", "button.0", "button.x", "0x1:", "12:34", "0x10000:0x1"}) {
    EXPECT_FALSE(hid::parse_usage_name(name)) << name;
  }
}

struct BadDevices {
  std::string text;
  int line;
  std::string field;
};

class DeviceConfigRejects : public testing::TestWithParam<BadDevices> {};

TEST_P(DeviceConfigRejects, NamingFileLineAndKey) {
  auto config = parse_device_config(GetParam().text, "conf/inputd.toml");
  ASSERT_FALSE(config.ok()) << GetParam().text;
  EXPECT_EQ(config.error().file, "conf/inputd.toml");
  EXPECT_EQ(config.error().line, GetParam().line) << config.error().describe();
  EXPECT_EQ(config.error().field, GetParam().field) << config.error().describe();
}

INSTANTIATE_TEST_SUITE_P(
    Table, DeviceConfigRejects,
    testing::Values(
        BadDevices{"gpio = 3\n", 1, "gpio"}, BadDevices{"[gpio]\nknob0 = 1\n", 2, "gpio.knob0"},
        BadDevices{"[gpio.knob0]\nb = 27\n", 1, "gpio.knob0.a"},
        BadDevices{"[gpio.knob0]\na = -1\nb = 27\n", 2, "gpio.knob0.a"},
        BadDevices{"[gpio.knob0]\na = 17\nb = \"27\"\n", 3, "gpio.knob0.b"},
        BadDevices{"[gpio.knob0]\na = 17\nb = 27\nsw = 22\n", 1, "gpio.knob0.button"},
        BadDevices{"[gpio.knob0]\na = 17\nb = 27\nbutton = \"b\"\n", 4, "gpio.knob0.button"},
        BadDevices{"[gpio.knob0]\na = 17\nb = 17\n", 3, "gpio.knob0.b"},
        BadDevices{"[gpio.knob0]\na = 17\nb = 27\nsw = 17\nbutton = \"b\"\n", 4, "gpio.knob0.sw"},
        BadDevices{"[gpio.knob0]\na = 17\nb = 27\nsteps_per_detent = 3\n", 4,
                   "gpio.knob0.steps_per_detent"},
        BadDevices{"[gpio.knob0]\na = 17\nb = 27\nacceleration = 1\n", 4,
                   "gpio.knob0.acceleration"},
        BadDevices{"[gpio.knob0]\na = 17\nb = 27\nspeed = 2\n", 4, "gpio.knob0.speed"},
        BadDevices{"[hid.dial]\nvid = 0x045e\nusages = { dial = \"k\" }\n", 2, "hid.dial.vid"},
        BadDevices{"[hid.dial]\nusages = { dial = \"k\" }\npid = 1\n", 3, "hid.dial.pid"},
        BadDevices{"[hid.dial]\nvid = 0x10000\npid = 1\n", 2, "hid.dial.vid"},
        BadDevices{"[hid.dial]\n", 1, "hid.dial.usages"},
        BadDevices{"[hid.dial]\nusages = {}\n", 2, "hid.dial.usages"},
        BadDevices{"[hid.dial]\nusages = { knob = \"k\" }\n", 2, "hid.dial.usages.knob"},
        BadDevices{"[hid.dial]\nusages = { dial = 3 }\n", 2, "hid.dial.usages.dial"},
        BadDevices{"[evdev.pm]\nturn = \"knob0\"\n", 1, "evdev.pm.name"},
        BadDevices{"[evdev.pm]\nname = \"Griffin PowerMate\"\n", 1, "evdev.pm.turn"},
        BadDevices{"[evdev.pm]\nname = \"\"\nturn = \"k\"\n", 2, "evdev.pm.name"},
        BadDevices{"[evdev.pm]\nname = \"P\"\nturn = \"k\"\ngrab = \"yes\"\n", 4, "evdev.pm.grab"},
        BadDevices{"[evdev.pm\n", 1, ""}));

}  // namespace
}  // namespace hatchlight::inputd
