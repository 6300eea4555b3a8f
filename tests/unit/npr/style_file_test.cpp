// Styles as data: the shipped styles.toml has every value of the `style` control and they
// differ in what a style is for; every kind of mistake names file, line and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "npr/style_file.h"

namespace hatchlight::npr {
namespace {

const std::string kBoth = "[ink]\n[copper]\n";

std::string write_styles(const std::string& text) {
  static int counter = 0;
  std::string path =
      (std::filesystem::temp_directory_path() / ("hatchlight_styles_" + std::to_string(getpid()) +
                                                 "_" + std::to_string(counter++) + ".toml"))
          .string();
  std::ofstream(path) << text;
  return path;
}

// The error after "PATH", or "" when the text loaded.
std::string load_error(const std::string& text) {
  const std::string path = write_styles(text);
  try {
    load_style_file(path);
  } catch (const StyleError& error) {
    std::filesystem::remove(path);
    std::string message = error.what();
    EXPECT_EQ(message.rfind(path + ":", 0), 0u) << "error must start with the file: " << message;
    return message.substr(path.size());
  }
  std::filesystem::remove(path);
  return "";
}

TEST(StyleFile, ShippedStylesAreInkAndCopperAndDiffer) {
  const std::vector<Style> styles = load_shipped_styles();
  ASSERT_EQ(styles.size(), 2u);
  const Style& ink = find_style(styles, "ink");
  const Style& copper = find_style(styles, "copper");
  EXPECT_NE(ink.light_hatch_angle_deg, copper.light_hatch_angle_deg);
  EXPECT_NE(ink.shadow_hatch_angle_deg, copper.shadow_hatch_angle_deg);
  EXPECT_NE(ink.stroke_width_texels, copper.stroke_width_texels);
  EXPECT_NE(ink.hatch_density, copper.hatch_density);
  EXPECT_NE(ink.ink_srgb, copper.ink_srgb);
  EXPECT_NE(ink.paper_srgb, copper.paper_srgb);
  EXPECT_THROW(find_style(styles, "pencil"), std::out_of_range);
}

// Styles are data: a museum adds its own tables, as many as kMaxStyles, in the file's order.
TEST(StyleFile, AnyNumberOfStylesInTheFilesOrder) {
  const std::string path = write_styles("[zinc]\n[charcoal]\nhatch_density = 2\n[ink]\n");
  const std::vector<Style> styles = load_style_file(path);
  std::filesystem::remove(path);
  EXPECT_EQ(style_names(styles), (std::vector<std::string>{"zinc", "charcoal", "ink"}));
  EXPECT_EQ(find_style(styles, "charcoal").hatch_density, 2.0f);

  std::string too_many;
  for (std::size_t i = 0; i <= kMaxStyles; ++i) too_many += "[s" + std::to_string(i) + "]\n";
  EXPECT_NE(load_error(too_many).find(": more than 16 styles"), std::string::npos);
}

TEST(StyleFile, FieldsAreRead) {
  const std::string path = write_styles(
      "[ink]\nshadow_hatch_angle_deg = -30\nink_srgb = [0.5, 0.25, 0]\nstroke_width_texels = 1.5\n"
      "outline_width_scale = 2\n[copper]\n");
  const std::vector<Style> styles = load_style_file(path);
  std::filesystem::remove(path);
  const Style& ink = find_style(styles, "ink");
  EXPECT_EQ(ink.shadow_hatch_angle_deg, -30.0f);
  EXPECT_EQ(ink.ink_srgb, glm::vec3(0.5f, 0.25f, 0.0f));
  EXPECT_EQ(ink.stroke_width_texels, 1.5f);
  EXPECT_EQ(ink.outline_width_scale, 2.0f);
  EXPECT_EQ(tonal_art_map_params(ink).stroke.width_texels, 1.5f);
  EXPECT_EQ(find_style(styles, "copper").shadow_hatch_angle_deg, Style{}.shadow_hatch_angle_deg);
}

TEST(StyleFile, ErrorsNameLineAndField) {
  struct Case {
    std::string text;
    std::string expected;  // after "PATH"
  };
  const Case cases[] = {
      {"[Pencil]\n", ":1: Pencil: a style's name is 1 to 32 of a-z"},
      {"", ": style: no style: the file needs at least one table"},
      {"ink = 3\n[copper]\n", ":1: ink: expected a table [ink]"},
      {"[ink]\nhatch_angle = 3\n[copper]\n", ":2: ink.hatch_angle: unknown field"},
      {"[ink]\n[copper]\nstroke_width_texels = 9\n", ":3: copper.stroke_width_texels: must be"},
      {"[ink]\nhatch_density = \"dense\"\n[copper]\n", ":2: ink.hatch_density: expected a number"},
      {"[ink]\nink_srgb = [0.1, 0.2]\n[copper]\n", ":2: ink.ink_srgb: expected [x, y, z]"},
      {"[ink]\npaper_srgb = [1.5, 0.2, 0.1]\n[copper]\n", ":2: ink.paper_srgb: components must be"},
      {"[ink]\npaper_srgb = [-0.5, 0.2, 0.1]\n[copper]\n",
       ":2: ink.paper_srgb: components must be in [0, 1]"},
      {"[ink]\nink_srgb = [0.9, 0.9, 0.9]\npaper_srgb = [0.92, 0.9, 0.9]\n[copper]\n",
       ":2: ink.ink_srgb: too close to paper_srgb"},
      {"[ink\n", ":1:"},  // TOML syntax error
  };
  for (const Case& c : cases) {
    const std::string error = load_error(c.text);
    EXPECT_NE(error.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in '" << error << "'";
  }
}

}  // namespace
}  // namespace hatchlight::npr
