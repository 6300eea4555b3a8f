// `--rotation` and `--mirror` as `render` and `run` take them: parsed, laid over the settings
// file's, and bad values refused naming the option.
#include "app/display_options.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace hatchlight::app {
namespace {

// Parses `args` as a subcommand's options; the CLI11 error's text, or "" when they parse.
std::string parse(DisplayTransformFlags& flags, std::vector<std::string> args) {
  CLI::App app{"hatchlight"};
  add_display_transform_options(app, flags);
  std::reverse(args.begin(), args.end());  // CLI11 takes them reversed
  try {
    app.parse(args);
  } catch (const CLI::ParseError& error) {
    return error.what();
  }
  return "";
}

TEST(DisplayOptions, ReadRotationAndMirrorOverTheSettings) {
  DisplayTransformFlags flags;
  ASSERT_EQ(parse(flags, {"--rotation", "270", "--mirror", "vertical"}), "");
  EXPECT_EQ(flags.over({}), (platform::DisplayTransform{270, platform::Mirror::Vertical}));
  DisplayTransformFlags mirror_only;
  ASSERT_EQ(parse(mirror_only, {"--mirror", "horizontal"}), "");
  // The settings file's rotation stays where no --rotation was given.
  EXPECT_EQ(mirror_only.over({90, platform::Mirror::None}),
            (platform::DisplayTransform{90, platform::Mirror::Horizontal}));
  DisplayTransformFlags none;
  ASSERT_EQ(parse(none, {}), "");
  EXPECT_EQ(none.over({180, platform::Mirror::Vertical}),
            (platform::DisplayTransform{180, platform::Mirror::Vertical}));
}

TEST(DisplayOptions, BadValuesAreRefusedNamingTheOption) {
  for (const char* bad : {"45", "-90", "360", "90deg", "ninety", ""}) {
    DisplayTransformFlags flags;
    EXPECT_EQ(parse(flags, {"--rotation", bad}),
              std::string("--rotation: expected 0, 90, 180 or 270, got '") + bad + "'");
  }
  for (const char* bad : {"Horizontal", "left-right", "flip"}) {
    DisplayTransformFlags flags;
    EXPECT_EQ(parse(flags, {"--mirror", bad}),
              std::string("--mirror: expected none, horizontal or vertical, got '") + bad + "'");
  }
}

}  // namespace
}  // namespace hatchlight::app
