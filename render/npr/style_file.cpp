#include "npr/style_file.h"

#include <algorithm>

#include "control/util/toml_reader.h"
#include "control/vocabulary.h"
#include "scene/scene.h"

namespace hatchlight::npr {
namespace {

using util::Range;
using util::TomlReader;

constexpr Range<float> kHatchAngleDeg{-180.0f, 180.0f};
constexpr Range<float> kFraction{0.0f, 1.0f};  // tone and ink amounts

Style read_style(const TomlReader& fields, const std::string& name) {
  Style style;
  style.name = name;
  fields.number("light_hatch_angle_deg", kHatchAngleDeg, style.light_hatch_angle_deg);
  fields.number("shadow_hatch_angle_deg", kHatchAngleDeg, style.shadow_hatch_angle_deg);
  fields.number("hatch_density", Range<float>{0.25f, 4.0f}, style.hatch_density);
  // Up to 3 texels: wider strokes would not fit the tonal art map's coarsest stroke level.
  fields.number("stroke_width_texels", Range<float>{0.75f, 3.0f}, style.stroke_width_texels);
  fields.number("ambient_tone", kFraction, style.ambient_tone);
  fields.number("shadow_ink_near", kFraction, style.shadow_ink_near);
  fields.number("shadow_ink_far", kFraction, style.shadow_ink_far);
  fields.number("occluder_falloff_m", Range<float>{0.01f, 100.0f}, style.occluder_falloff_m);
  fields.colour("ink_srgb", style.ink_srgb);
  fields.colour("paper_srgb", style.paper_srgb);
  fields.number("outline_width_scale", Range<float>{0.0f, 4.0f}, style.outline_width_scale);
  fields.colour("glow_srgb", style.glow_srgb);
  fields.reject_unknown();
  if (glm::length(style.paper_srgb - style.ink_srgb) < 0.1f) {
    fields.fail(fields.node("ink_srgb"), "ink_srgb", "too close to paper_srgb to read");
  }
  return style;
}

// Every table of the file is a style, named as a value of the style control.
std::vector<Style> read_styles(const TomlReader& top) {
  const control::KeySpec& spec = *control::find_key("style");
  std::vector<Style> styles;
  for (const auto& [key, node] : top.table()) {
    const std::string name(key.str());
    if (std::find(spec.choices.begin(), spec.choices.end(), name) == spec.choices.end()) {
      top.fail(&node, name,
               "not a value of the style control (" + control::describe_range(spec) + ")");
    }
    if (!node.is_table()) top.fail(&node, name, "expected a table [" + name + "]");
    styles.push_back(read_style(*top.section(name), name));
  }
  for (std::string_view choice : spec.choices) {
    if (std::none_of(styles.begin(), styles.end(),
                     [&](const Style& s) { return s.name == choice; })) {
      top.fail(nullptr, std::string(choice), "missing table [" + std::string(choice) + "]");
    }
  }
  return styles;
}

}  // namespace

std::vector<Style> load_style_file(const std::string& path) {
  return util::rethrow_as<StyleError>([&] {
    const toml::table root =
        util::parse_toml_file(path, util::kMaxSettingsFileBytes, "a style file");
    return read_styles(TomlReader(path, "", root, util::kSceneWording));
  });
}

std::vector<Style> load_shipped_styles() {
  std::optional<std::string> path = scene::find_config_file("styles.toml");
  if (!path) {
    throw StyleError("styles.toml: not in " + scene::config_search_text());
  }
  return load_style_file(*path);
}

const Style& find_style(const std::vector<Style>& styles, const std::string& name) {
  for (const Style& style : styles) {
    if (style.name == name) return style;
  }
  throw std::out_of_range("no style '" + name + "'");
}

}  // namespace hatchlight::npr
