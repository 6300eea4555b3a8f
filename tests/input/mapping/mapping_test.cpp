#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mapping/mapping.h"

namespace hatchlight::mapping {
namespace {

using control::Update;

Mapping parse_ok(const std::string& text) {
  auto mapping = Mapping::parse(text, "test.toml");
  if (!mapping) ADD_FAILURE() << mapping.error().describe();
  return std::move(mapping).value();
}

InputEvent turn(const std::string& input, std::int64_t detents) {
  return {input, InputEvent::Kind::Turn, detents};
}
InputEvent press(const std::string& input) { return {input, InputEvent::Kind::Press, 0}; }

TEST(Mapping, WrapsAzimuthBothWays) {
  Mapping mapping = parse_ok(R"(
[input.knob0]
key = "light.azimuth"
action = "step"
step = 10.0
initial = 350.0
)");
  EXPECT_EQ(mapping.full_state(), (Update{{"light.azimuth", 350.0}}));
  EXPECT_EQ(mapping.apply(turn("knob0", 2)), (Update{{"light.azimuth", 10.0}}));
  EXPECT_EQ(mapping.apply(turn("knob0", -3)), (Update{{"light.azimuth", 340.0}}));
  EXPECT_EQ(mapping.apply(turn("knob0", 2)), (Update{{"light.azimuth", 0.0}}));  // never 360
  EXPECT_EQ(mapping.apply(turn("knob0", 72)), Update{});  // two full turns: no change
}

TEST(Mapping, ClampsWithinConfiguredRangeAndReportsNoChangeAtTheEnd) {
  Mapping mapping = parse_ok(R"(
[input.knob1]
key = "light.elevation"
action = "step"
step = 5
mode = "clamp"
range = [5.0, 85.0]
)");
  EXPECT_EQ(mapping.full_state(), (Update{{"light.elevation", 55.0}}));
  EXPECT_EQ(mapping.apply(turn("knob1", 100)), (Update{{"light.elevation", 85.0}}));
  EXPECT_EQ(mapping.apply(turn("knob1", 1)), Update{});
  EXPECT_EQ(mapping.apply(turn("knob1", -1)), (Update{{"light.elevation", 80.0}}));
  EXPECT_EQ(mapping.apply(turn("knob1", -1000)), (Update{{"light.elevation", 5.0}}));
}

TEST(Mapping, ReloadCarriesTheKnobsOverWithinTheNewRanges) {
  Mapping before = parse_ok(R"(
[input.knob0]
key = "light.azimuth"
action = "step"
step = 10.0
initial = 0.0
[input.knob1]
key = "light.elevation"
action = "step"
step = 5
mode = "clamp"
range = [5.0, 85.0]
[input.button0]
key = "technique"
action = "cycle"
values = ["pcf", "map", "pcss"]
)");
  before.apply(turn("knob0", 4));
  before.apply(turn("knob1", 100));
  before.apply(press("button0"));
  before.apply(press("button0"));
  ASSERT_EQ(before.full_state(), (Update{{"light.azimuth", 40.0},
                                         {"light.elevation", 85.0},
                                         {"technique", std::string("pcss")}}));
  // The re-read file narrows the elevation, drops pcss from the cycle, adds a key.
  Mapping after = parse_ok(R"(
[input.knob0]
key = "light.azimuth"
action = "step"
step = 5.0
[input.knob1]
key = "light.elevation"
action = "step"
step = 5
mode = "clamp"
range = [10.0, 60.0]
[input.button0]
key = "technique"
action = "cycle"
values = ["pcf", "map"]
[input.button1]
key = "glow.enabled"
action = "toggle"
)");
  after.carry_over(before.full_state());
  EXPECT_EQ(after.full_state(), (Update{{"light.azimuth", 40.0},
                                        {"light.elevation", 60.0},
                                        {"technique", std::string("pcf")},
                                        {"glow.enabled", false}}));
  EXPECT_EQ(after.apply(turn("knob0", 1)), (Update{{"light.azimuth", 45.0}}));
}

TEST(Mapping, IntKeysStayIntegers) {
  Mapping mapping = parse_ok("[input.knob2]\nkey = \"pcf.taps\"\naction = \"step\"\nstep = 4\n");
  EXPECT_EQ(mapping.apply(turn("knob2", 2)), (Update{{"pcf.taps", std::int64_t{16}}}));
  EXPECT_EQ(mapping.apply(turn("knob2", 100)), (Update{{"pcf.taps", std::int64_t{64}}}));
}

TEST(Mapping, ButtonCyclesEnumAndTogglesBool) {
  Mapping mapping = parse_ok(R"(
[input.button0]
key = "technique"
action = "cycle"
values = ["pcf", "map", "pcss"]

[input.button1]
key = "glow.enabled"
action = "toggle"
)");
  EXPECT_EQ(mapping.full_state(),
            (Update{{"technique", std::string("pcf")}, {"glow.enabled", false}}));
  EXPECT_EQ(mapping.apply(press("button0")), (Update{{"technique", std::string("map")}}));
  EXPECT_EQ(mapping.apply({"button0", InputEvent::Kind::Release, 0}), Update{});
  EXPECT_EQ(mapping.apply(press("button0")), (Update{{"technique", std::string("pcss")}}));
  EXPECT_EQ(mapping.apply(press("button0")), (Update{{"technique", std::string("pcf")}}));
  EXPECT_EQ(mapping.apply(turn("button0", 1)), Update{});
  EXPECT_EQ(mapping.apply(press("button1")), (Update{{"glow.enabled", true}}));
  EXPECT_EQ(mapping.apply(press("nothing")), Update{});
}

TEST(Mapping, TwoInputsOnOneKeyShareTheValue) {
  Mapping mapping = parse_ok(R"(
[input.knob0]
key = "light.azimuth"
action = "step"
step = 1.0
[input.dial0]
key = "light.azimuth"
action = "step"
step = 0.5
)");
  ASSERT_EQ(mapping.full_state().size(), 1u);
  mapping.apply(turn("knob0", 10));
  EXPECT_EQ(mapping.apply(turn("dial0", 2)), (Update{{"light.azimuth", 41.0}}));
}

TEST(Mapping, AbsoluteMapsTheInputRangeOntoTheKeyRange) {
  Mapping mapping = parse_ok(R"(
[input.slider0]
key = "light.elevation"
action = "absolute"
range = [10.0, 80.0]
initial = 10.0
[input.slider1]
key = "pcf.taps"
action = "absolute"
input_range = [0, 100]
)");
  auto position = [](const std::string& input, std::int64_t value) {
    return InputEvent{.input = input,
                      .kind = InputEvent::Kind::Position,
                      .position = value,
                      .position_min = 0,
                      .position_max = 255};
  };
  EXPECT_EQ(mapping.apply(position("slider0", 255)), (Update{{"light.elevation", 80.0}}));
  EXPECT_EQ(mapping.apply(position("slider0", 0)), (Update{{"light.elevation", 10.0}}));
  EXPECT_EQ(mapping.apply(turn("slider0", 3)), Update{});
  // input_range overrides the device's range; beyond it clamps.
  const control::KeySpec& taps = *control::find_key("pcf.taps");
  EXPECT_EQ(mapping.apply(position("slider1", 200)),
            (Update{{"pcf.taps", static_cast<std::int64_t>(taps.max)}}));
  EXPECT_EQ(mapping.apply(position("slider1", 0)),
            (Update{{"pcf.taps", static_cast<std::int64_t>(taps.min)}}));
}

TEST(Mapping, OneButtonShortAndLongPress) {
  Mapping mapping = parse_ok(R"(
[input.button0]
key = "technique"
action = "cycle"
values = ["pcf", "map"]
[input.button0_long]
input = "button0"
key = "glow.enabled"
action = "toggle"
trigger = "long_press"
)");
  EXPECT_EQ(mapping.apply(press("button0")), (Update{{"technique", std::string("map")}}));
  EXPECT_EQ(mapping.apply({.input = "button0", .kind = InputEvent::Kind::LongPress}),
            (Update{{"glow.enabled", true}}));
}

struct BadConfig {
  std::string text;
  int line;
  std::string field;
};

class MappingRejects : public testing::TestWithParam<BadConfig> {};

TEST_P(MappingRejects, NamingFileLineAndKey) {
  auto mapping = Mapping::parse(GetParam().text, "conf/inputd.toml");
  ASSERT_FALSE(mapping.ok()) << GetParam().text;
  EXPECT_EQ(mapping.error().file, "conf/inputd.toml");
  EXPECT_EQ(mapping.error().line, GetParam().line) << mapping.error().describe();
  EXPECT_EQ(mapping.error().field, GetParam().field) << mapping.error().describe();
  EXPECT_NE(mapping.error().describe().find("conf/inputd.toml:" + std::to_string(GetParam().line)),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Table, MappingRejects,
    testing::Values(
        BadConfig{"[input.knob0\nkey = 1\n", 1, ""},  // TOML syntax
        BadConfig{"\n[knobs]\n", 2, "knobs"}, BadConfig{"[input]\nknob0 = 3\n", 2, "input.knob0"},
        BadConfig{"[input.knob0]\naction = \"step\"\nstep = 1\n", 1, "input.knob0.key"},
        BadConfig{"[input.knob0]\nkey = \"light.height\"\naction = \"step\"\n", 2,
                  "input.knob0.key"},
        BadConfig{"[input.knob0]\nkey = 7\n", 2, "input.knob0.key"},
        BadConfig{"[input.button]\n\nkey = \"power\"\naction = \"cycle\"\n", 3,
                  "input.button.key"},  // the renderer's own: its schedule, ctl set power=
        BadConfig{"[input.knob0]\nkey = \"light.azimuth\"\naction = \"spin\"\n", 3,
                  "input.knob0.action"},
        BadConfig{"[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\n", 1,
                  "input.knob0.step"},
        BadConfig{"[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\n\nstep = 0\n", 5,
                  "input.knob0.step"},
        BadConfig{"[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = \"x\"\n", 4,
                  "input.knob0.step"},
        BadConfig{"[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = nan\n", 4,
                  "input.knob0.step"},
        BadConfig{
            "[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = 1\nspeed = 2\n", 5,
            "input.knob0.speed"},
        BadConfig{"[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = 1\nmode = "
                  "\"bounce\"\n",
                  5, "input.knob0.mode"},
        BadConfig{"[input.knob0]\nkey = \"light.elevation\"\naction = \"step\"\nstep = 1\nrange = "
                  "[0, 100]\n",
                  5, "input.knob0.range"},
        BadConfig{"[input.knob0]\nkey = \"light.elevation\"\naction = \"step\"\nstep = 1\nrange = "
                  "[50, 10]\n",
                  5, "input.knob0.range"},
        BadConfig{
            "[input.knob0]\nkey = \"light.elevation\"\naction = \"step\"\nstep = 1\nrange = [10]\n",
            5, "input.knob0.range"},
        BadConfig{"[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = 1\nmode = "
                  "\"clamp\"\n",
                  1, "input.knob0.range"},
        BadConfig{
            "[input.knob0]\nkey = \"light.elevation\"\naction = \"step\"\nstep = 1\ninitial = 95\n",
            5, "input.knob0.initial"},
        BadConfig{"[input.knob0]\nkey = \"pcf.taps\"\naction = \"step\"\nstep = 1.5\n", 4,
                  "input.knob0.step"},
        BadConfig{
            "[input.knob0]\nkey = \"pcf.taps\"\naction = \"step\"\nstep = 1\nmode = \"wrap\"\n", 5,
            "input.knob0.mode"},
        BadConfig{"[input.knob0]\nkey = \"technique\"\naction = \"step\"\nstep = 1\n", 2,
                  "input.knob0.key"},
        BadConfig{"[input.b]\nkey = \"light.azimuth\"\naction = \"cycle\"\n", 2, "input.b.key"},
        BadConfig{
            "[input.b]\nkey = \"technique\"\naction = \"cycle\"\nvalues = [\"pcf\", \"laser\"]\n",
            4, "input.b.values"},
        BadConfig{
            "[input.b]\nkey = \"technique\"\naction = \"cycle\"\nvalues = [\"pcf\", \"pcf\"]\n", 4,
            "input.b.values"},
        BadConfig{"[input.b]\nkey = \"technique\"\naction = \"cycle\"\nvalues = []\n", 4,
                  "input.b.values"},
        BadConfig{"[input.b]\nkey = \"technique\"\naction = \"cycle\"\nstep = 1\n", 4,
                  "input.b.step"},
        BadConfig{"[input.b]\nkey = \"technique\"\naction = \"cycle\"\nvalues = [\"map\"]\ninitial "
                  "= \"pcf\"\n",
                  5, "input.b.initial"},
        BadConfig{"[input.b]\nkey = \"glow.enabled\"\naction = \"toggle\"\ninitial = 1\n", 4,
                  "input.b.initial"},
        BadConfig{"[input.b]\nkey = \"technique\"\naction = \"toggle\"\n", 2, "input.b.key"},
        BadConfig{"[input.s]\nkey = \"light.elevation\"\naction = \"absolute\"\nstep = 1\n", 4,
                  "input.s.step"},
        BadConfig{
            "[input.s]\nkey = \"light.elevation\"\naction = \"absolute\"\ninput_range = [5, 5]\n",
            4, "input.s.input_range"},
        BadConfig{"[input.s]\nkey = \"light.azimuth\"\naction = \"absolute\"\n", 1,
                  "input.s.range"},
        BadConfig{"[input.s]\nkey = \"technique\"\naction = \"absolute\"\n", 2, "input.s.key"},
        BadConfig{"[input.k]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = 1\ninput_range = "
                  "[0, 1]\n",
                  5, "input.k.input_range"},
        BadConfig{"[input.b]\nkey = \"glow.enabled\"\naction = \"toggle\"\ntrigger = \"double\"\n",
                  4, "input.b.trigger"},
        BadConfig{"[input.k]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = 1\ntrigger = "
                  "\"press\"\n",
                  5, "input.k.trigger"},
        BadConfig{"[input.b]\ninput = \"\"\nkey = \"glow.enabled\"\naction = \"toggle\"\n", 2,
                  "input.b.input"}));

// [mqtt] belongs to the room publisher (control/room/mqtt_settings.h): the mapping skips it.
TEST(Mapping, AcceptsTheMqttSection) {
  auto mapping = Mapping::parse(
      "[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = 2\n"
      "[mqtt]\nenabled = true\nexhibit = \"gallery\"\n",
      "inputd.toml");
  EXPECT_TRUE(mapping.ok()) << mapping.error().describe();
}

TEST(Mapping, MissingFileIsNamed) {
  auto mapping = Mapping::load("/nonexistent/inputd.toml");
  ASSERT_FALSE(mapping.ok());
  EXPECT_EQ(mapping.error().describe(), "/nonexistent/inputd.toml: No such file or directory");
}

// inputd.toml's readers (mapping, devices, camera, [mqtt]) all open it this way, at the start
// and on SIGHUP, where an error keeps the running settings (run_command.cpp). A directory used
// to read as an empty file: the daemon ran with no mapping, or dropped it on reload.
TEST(Mapping, AConfigOfTheWrongKindOrSizeIsRefusedByName) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("inputd-kinds-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "inputd.toml");
  const std::string fifo = (dir / "fifo.toml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string huge = (dir / "huge.toml").string();
  std::ofstream{huge};
  std::filesystem::resize_file(huge, 5'000'000);
  const std::string locked = (dir / "locked.toml").string();
  std::ofstream(locked) << "[input.knob0]\n";
  ::chmod(locked.c_str(), 0);

  const auto error_of = [](const std::string& path) {
    const auto mapping = Mapping::load(path);
    return mapping ? std::string("loaded") : mapping.error().describe();
  };
  EXPECT_EQ(error_of((dir / "inputd.toml").string()),
            (dir / "inputd.toml").string() + ": is a directory, not a file");
  EXPECT_EQ(error_of(fifo), fifo + ": is a FIFO, not a file");  // and did not wait for a writer
  EXPECT_EQ(error_of(huge), huge + ": 5 MB; at most 4 MB for a settings file");
  if (::geteuid() != 0) {  // root reads anything
    EXPECT_EQ(error_of(locked), locked + ": Permission denied");
  }
  std::filesystem::remove_all(dir);
}

TEST(ShippedConfig, LoadsAndDrivesTheDemoInputs) {
  auto mapping = Mapping::load(HATCHLIGHT_SOURCE_DIR "/config/inputd.toml");
  ASSERT_TRUE(mapping.ok()) << mapping.error().describe();
  for (const char* input : {"knob0", "knob1", "button0"})
    EXPECT_TRUE(mapping.value().maps(input)) << input;
  EXPECT_EQ(mapping.value().apply(press("button0")), (Update{{"technique", std::string("map")}}));
}

TEST(Mapping, AssignedValuesJoinTheStateAndTheKnobsGoOnFromThem) {
  Mapping mapping =
      parse_ok("[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = 5.0\n");
  // Show control set the knob's key and one no binding drives: both are the state now.
  EXPECT_EQ(mapping.assign({{"glow.enabled", true}, {"light.azimuth", 90.0}}),
            (Update{{"glow.enabled", true}, {"light.azimuth", 90.0}}));
  EXPECT_EQ(mapping.full_state(),
            (Update{{"light.azimuth", 90.0}, {"glow.enabled", true}}));  // vocabulary order
  // The last writer wins: the knob steps from the assigned value, not its own last one.
  EXPECT_EQ(mapping.apply(turn("knob0", 1)), (Update{{"light.azimuth", 95.0}}));
  // An assignment that changes nothing is not reported.
  EXPECT_EQ(mapping.assign({{"light.azimuth", 95.0}, {"glow.enabled", true}}), Update{});
}

}  // namespace
}  // namespace hatchlight::mapping
