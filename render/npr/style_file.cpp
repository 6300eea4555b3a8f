#include "npr/style_file.h"

#include <algorithm>
#include <utility>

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

// Every table of the file is a style, its name a value the style control then takes; in the
// file's order (toml++ keeps a table's keys sorted), so the first table is the default.
std::vector<Style> read_styles(const TomlReader& top) {
  std::vector<std::pair<const toml::key*, const toml::node*>> tables;
  for (const auto& [key, node] : top.table()) tables.emplace_back(&key, &node);
  std::sort(tables.begin(), tables.end(), [](const auto& a, const auto& b) {
    return a.second->source().begin.line < b.second->source().begin.line;
  });
  std::vector<Style> styles;
  for (const auto& [key, node_pointer] : tables) {
    const toml::node& node = *node_pointer;
    const std::string name(key->str());
    if (!control::is_choice_name(name)) {
      top.fail(&node, name,
               "a style's name is 1 to 32 of a-z, 0-9, _ and -, starting with a letter");
    }
    if (!node.is_table()) top.fail(&node, name, "expected a table [" + name + "]");
    if (styles.size() == kMaxStyles) {
      top.fail(&node, name, "more than " + std::to_string(kMaxStyles) + " styles");
    }
    styles.push_back(read_style(*top.section(name), name));
  }
  if (styles.empty()) top.fail(nullptr, "style", "no style: the file needs at least one table");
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

std::vector<std::string> style_names(const std::vector<Style>& styles) {
  std::vector<std::string> names;
  for (const Style& style : styles) names.push_back(style.name);
  return names;
}

const Style& find_style(const std::vector<Style>& styles, const std::string& name) {
  for (const Style& style : styles) {
    if (style.name == name) return style;
  }
  throw std::out_of_range("no style '" + name + "'");
}

}  // namespace hatchlight::npr
