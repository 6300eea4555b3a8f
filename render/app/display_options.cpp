#include "app/display_options.h"

#include <charconv>
#include <string>

#include <spdlog/fmt/fmt.h>

namespace hatchlight::app {

platform::DisplayTransform DisplayTransformFlags::over(platform::DisplayTransform base) const {
  if (rotation_deg) base.rotation_deg = *rotation_deg;
  if (mirror) base.mirror = *mirror;
  return base;
}

void add_display_transform_options(CLI::App& command, DisplayTransformFlags& flags) {
  command.add_option_function<std::string>(
      "--rotation",
      [&flags](const std::string& text) {
        int degrees = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), degrees);
        if (error != std::errc() || end != text.data() + text.size() ||
            !platform::is_rotation(degrees)) {
          throw CLI::ValidationError(
              "--rotation", fmt::format("expected {}, got '{}'", platform::kRotationChoices, text));
        }
        flags.rotation_deg = degrees;
      },
      "DEG: the picture turned counter-clockwise on the screen: 0, 90, 180 or 270 (90 and 270 "
      "draw a portrait picture on a landscape mode)");
  command.add_option_function<std::string>(
      "--mirror",
      [&flags](const std::string& text) {
        flags.mirror = platform::parse_mirror(text);
        if (!flags.mirror) {
          throw CLI::ValidationError(
              "--mirror", fmt::format("expected {}, got '{}'", platform::kMirrorChoices, text));
        }
      },
      "MODE: none, horizontal (left and right swapped: rear projection) or vertical");
}

}  // namespace hatchlight::app
