#include "npr/style_file.h"

#include <algorithm>

#include "control/vocabulary.h"
#include "scene/scene.h"
#include "scene/toml_field_reader.h"
#include "scene/toml_file.h"

namespace hatchlight::npr {
namespace {

using FieldReader = scene::TomlFieldReader<StyleError>;

Style read_style(const std::string& path, const std::string& name, const toml::table& table) {
  FieldReader fields(path, table, name);
  Style style;
  style.name = name;
  style.light_hatch_angle_deg = fields.number("light_hatch_angle_deg", style.light_hatch_angle_deg, -180.0f, 180.0f);
  style.shadow_hatch_angle_deg = fields.number("shadow_hatch_angle_deg", style.shadow_hatch_angle_deg, -180.0f, 180.0f);
  style.hatch_density = fields.number("hatch_density", style.hatch_density, 0.25f, 4.0f);
  // Up to 3 texels: wider strokes would not fit the tonal art map's coarsest stroke level.
  style.stroke_width_texels = fields.number("stroke_width_texels", style.stroke_width_texels, 0.75f, 3.0f);
  style.ambient_tone = fields.number("ambient_tone", style.ambient_tone, 0.0f, 1.0f);
  style.shadow_ink_near = fields.number("shadow_ink_near", style.shadow_ink_near, 0.0f, 1.0f);
  style.shadow_ink_far = fields.number("shadow_ink_far", style.shadow_ink_far, 0.0f, 1.0f);
  style.occluder_falloff_m = fields.number("occluder_falloff_m", style.occluder_falloff_m, 0.01f, 100.0f);
  style.ink_srgb = fields.colour("ink_srgb", style.ink_srgb);
  style.paper_srgb = fields.colour("paper_srgb", style.paper_srgb);
  style.outline_width_scale = fields.number("outline_width_scale", style.outline_width_scale, 0.0f, 4.0f);
  style.glow_srgb = fields.colour("glow_srgb", style.glow_srgb);
  fields.reject_unknown();
  if (glm::length(style.paper_srgb - style.ink_srgb) < 0.1f) {
    fields.fail(table.get("ink_srgb"), "ink_srgb", "too close to paper_srgb to read");
  }
  return style;
}

}  // namespace

std::vector<Style> load_style_file(const std::string& path) {
  const toml::table root = scene::parse_toml_file<StyleError>(path);
  const control::KeySpec& spec = *control::find_key("style");
  FieldReader top(path, root, "");
  std::vector<Style> styles;
  for (const auto& [key, node] : root) {
    const std::string name(key.str());
    if (std::find(spec.choices.begin(), spec.choices.end(), name) == spec.choices.end()) {
      top.fail(&node, name, "not a value of the style control (" + control::describe_range(spec) + ")");
    }
    const toml::table* table = node.as_table();
    if (table == nullptr) top.fail(&node, name, "expected a table [" + name + "]");
    styles.push_back(read_style(path, name, *table));
  }
  for (std::string_view choice : spec.choices) {
    if (std::none_of(styles.begin(), styles.end(), [&](const Style& s) { return s.name == choice; })) {
      top.fail(nullptr, std::string(choice), "missing table [" + std::string(choice) + "]");
    }
  }
  return styles;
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
