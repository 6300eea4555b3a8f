#include "control/vocabulary.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "control/technique_names.h"

namespace hatchlight::control {

namespace {

KeySpec float_key(std::string_view key, std::string_view unit, double min, double max,
                  double default_value, std::string_view help) {
  return KeySpec{.key = key,
                 .type = ValueType::Float,
                 .unit = unit,
                 .min = min,
                 .max = max,
                 .default_value = default_value,
                 .help = help};
}

KeySpec int_key(std::string_view key, std::string_view unit, double min, double max,
                std::int64_t default_value, std::string_view help) {
  return KeySpec{.key = key,
                 .type = ValueType::Int,
                 .unit = unit,
                 .min = min,
                 .max = max,
                 .default_value = default_value,
                 .help = help};
}

KeySpec bool_key(std::string_view key, bool default_value, std::string_view help) {
  return KeySpec{.key = key, .type = ValueType::Bool, .default_value = default_value, .help = help};
}

KeySpec enum_key(std::string_view key, std::vector<std::string_view> choices,
                 std::string_view default_value, std::string_view help) {
  return KeySpec{.key = key,
                 .type = ValueType::Enum,
                 .choices = std::move(choices),
                 .default_value = std::string(default_value),
                 .help = help};
}

std::vector<KeySpec> build_vocabulary() {
  KeySpec azimuth = float_key("light.azimuth", "deg", 0.0, 360.0, 30.0,
                              "light direction around the vertical axis, clockwise from +Z");
  azimuth.max_exclusive = true;
  azimuth.wraps = true;
  return {
      azimuth,
      float_key("light.elevation", "deg", -90.0, 90.0, 55.0, "light height above the horizon"),
      float_key("light.distance", "m", 0.5, 50.0, 6.0, "light distance from the scene centre"),
      float_key("light.radius", "m", 0.0, 5.0, 0.2,
                "light source radius (soft shadows: pcss, area)"),
      enum_key("technique", {kTechniqueNames.begin(), kTechniqueNames.end()}, kPcfTechnique,
               "shadow technique producing the visibility buffer"),
      int_key("shadow.map_size", "texels", 256, 4096, 1024, "shadow map width and height"),
      int_key("pcf.taps", "", 1, 64, 8, "shadow map samples per pixel for pcf"),
      enum_key("volume.mode", {"auto", "zpass", "zfail"}, "auto",
               "shadow volume counting: z-pass or z-fail chosen per caster, or forced"),
      int_key("pcss.blocker_samples", "", 1, 64, 16, "pcss blocker-search taps per pixel"),
      int_key("pcss.filter_samples", "", 1, 64, 16, "pcss filter taps per pixel"),
      int_key("area.samples", "", 1, 256, 16,
              "area: point samples on the disc light (one shadow map each)"),
      [] {
        KeySpec style = enum_key("style", {"ink", "copper"}, "ink",
                                 "pen style: paper and ink palette (a table of styles.toml)");
        style.open_choices = true;
        return style;
      }(),
      bool_key("outline.enabled", true, "draw depth and normal edge outlines"),
      float_key("outline.width_px", "px", 0.0, 8.0, 1.5, "outline stroke width"),
      bool_key("glow.enabled", false, "glow round the scene's objects marked glow = true"),
      enum_key("mode", {"normal", "mixed"}, "normal",
               "normal scene, or mixed reality over the camera plate"),
      enum_key("power", {"on", "off"}, "on",
               "the display; [schedule] switches it, a set holds until the next scheduled change"),
  };
}

template <class T>
std::optional<T> parse_number(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

Error error_for(const KeySpec& spec, std::string message) {
  return Error{std::string(spec.key), std::move(message)};
}

std::string format_bound(double bound) { return format_value(bound); }

}  // namespace

const std::vector<KeySpec>& vocabulary() {
  static const std::vector<KeySpec> table = build_vocabulary();
  return table;
}

const KeySpec* find_key(std::string_view key) {
  for (const KeySpec& spec : vocabulary()) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

std::string_view type_name(ValueType type) {
  switch (type) {
    case ValueType::Float:
      return "float";
    case ValueType::Int:
      return "int";
    case ValueType::Bool:
      return "bool";
    case ValueType::Enum:
      return "enum";
  }
  return "?";
}

bool is_choice_name(std::string_view name) {
  constexpr std::size_t kMaxChoiceNameBytes = 32;
  if (name.empty() || name.size() > kMaxChoiceNameBytes) return false;
  if (name.front() < 'a' || name.front() > 'z') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::string describe_range(const KeySpec& spec) {
  switch (spec.type) {
    case ValueType::Float:
    case ValueType::Int:
      return "[" + format_bound(spec.min) + ", " + format_bound(spec.max) +
             (spec.max_exclusive ? ")" : "]");
    case ValueType::Bool:
      return "true|false";
    case ValueType::Enum: {
      std::string names;
      for (std::string_view choice : spec.choices) {
        if (!names.empty()) names += '|';
        names += choice;
      }
      return spec.open_choices ? names + "|..." : names;
    }
  }
  return {};
}

std::optional<Error> check_value(const KeySpec& spec, const Value& value) {
  const auto wrong_type = [&] {
    return error_for(spec,
                     "expected " + std::string(type_name(spec.type)) + " " + describe_range(spec));
  };
  const auto in_range = [&](double v) {
    return v >= spec.min && (spec.max_exclusive ? v < spec.max : v <= spec.max);
  };
  const auto out_of_range = [&](const Value& v) {
    return error_for(spec, "out of range " + describe_range(spec) + ": " + format_value(v));
  };
  switch (spec.type) {
    case ValueType::Float: {
      const double* v = std::get_if<double>(&value);
      if (!v) return wrong_type();
      if (!std::isfinite(*v)) return error_for(spec, "must be a finite number");
      if (!in_range(*v)) return out_of_range(value);
      return std::nullopt;
    }
    case ValueType::Int: {
      const std::int64_t* v = std::get_if<std::int64_t>(&value);
      if (!v) return wrong_type();
      if (!in_range(static_cast<double>(*v))) return out_of_range(value);
      return std::nullopt;
    }
    case ValueType::Bool:
      if (!std::holds_alternative<bool>(value)) return wrong_type();
      return std::nullopt;
    case ValueType::Enum: {
      const std::string* v = std::get_if<std::string>(&value);
      if (!v) return wrong_type();
      for (std::string_view choice : spec.choices) {
        if (choice == *v) return std::nullopt;
      }
      if (spec.open_choices) {
        if (is_choice_name(*v)) return std::nullopt;
        return error_for(spec, "'" + *v +
                                   "' is not a name (1 to 32 of a-z, 0-9, _ and -, starting "
                                   "with a letter), expected " +
                                   describe_range(spec));
      }
      return error_for(spec, "unknown value '" + *v + "', expected " + describe_range(spec));
    }
  }
  return wrong_type();
}

Result<Value> parse_value(const KeySpec& spec, std::string_view text) {
  const auto not_a = [&](std::string_view what) {
    return error_for(spec, "expected " + std::string(what) + " " + describe_range(spec) +
                               ", got '" + std::string(text) + "'");
  };
  Value value;
  switch (spec.type) {
    case ValueType::Float: {
      std::optional<double> v = parse_number<double>(text);
      if (!v) return not_a("a number");
      value = *v;
      break;
    }
    case ValueType::Int: {
      std::optional<std::int64_t> v = parse_number<std::int64_t>(text);
      if (!v) return not_a("an integer");
      value = *v;
      break;
    }
    case ValueType::Bool:
      if (text == "true" || text == "on" || text == "1") {
        value = true;
      } else if (text == "false" || text == "off" || text == "0") {
        value = false;
      } else {
        return not_a("a boolean");
      }
      break;
    case ValueType::Enum:
      value = std::string(text);
      break;
  }
  if (std::optional<Error> error = check_value(spec, value)) return *error;
  return value;
}

std::string format_value(const Value& value) {
  struct Formatter {
    std::string operator()(double v) const {
      char buffer[64];
      auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
      return ec == std::errc() ? std::string(buffer, ptr) : std::string("nan");
    }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return v; }
  };
  return std::visit(Formatter{}, value);
}

}  // namespace hatchlight::control
