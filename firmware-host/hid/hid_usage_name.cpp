#include "hid/hid_usage_name.h"

#include <array>
#include <charconv>
#include <cstdio>
#include <utility>

namespace hatchlight::hid {

namespace {

// Generic Desktop usages a knob, slider or joystick controller reports (HUT 1.4, section 4).
constexpr std::array<std::pair<std::string_view, std::uint16_t>, 9> kDesktopUsages = {{
    {"x", 0x30},
    {"y", 0x31},
    {"z", 0x32},
    {"rx", 0x33},
    {"ry", 0x34},
    {"rz", 0x35},
    {"slider", 0x36},
    {"dial", 0x37},
    {"wheel", 0x38},
}};
constexpr std::string_view kButtonPrefix = "button.";

std::optional<std::uint32_t> parse_number(std::string_view text, int base) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::optional<std::uint16_t> parse_hex16(std::string_view text) {
  if (text.substr(0, 2) != "0x" && text.substr(0, 2) != "0X") return std::nullopt;
  const std::optional<std::uint32_t> value = parse_number(text.substr(2), 16);
  if (!value || *value > 0xFFFF) return std::nullopt;
  return static_cast<std::uint16_t>(*value);
}

}  // namespace

std::optional<ExtendedUsage> parse_usage_name(std::string_view name) {
  for (const auto& [known, id] : kDesktopUsages) {
    if (name == known) return extended_usage(usage_pages::generic_desktop, id);
  }
  if (name.starts_with(kButtonPrefix)) {
    const std::optional<std::uint32_t> number = parse_number(name.substr(kButtonPrefix.size()), 10);
    if (!number || *number == 0 || *number > 0xFFFF) return std::nullopt;
    return extended_usage(usage_pages::button, static_cast<std::uint16_t>(*number));
  }
  const auto colon = name.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const std::optional<std::uint16_t> page = parse_hex16(name.substr(0, colon));
  const std::optional<std::uint16_t> id = parse_hex16(name.substr(colon + 1));
  if (!page || !id) return std::nullopt;
  return extended_usage(*page, *id);
}

std::string usage_name(ExtendedUsage usage) {
  const std::uint16_t page = usage_page_of(usage);
  const std::uint16_t id = usage_id_of(usage);
  if (page == usage_pages::generic_desktop) {
    for (const auto& [known, known_id] : kDesktopUsages) {
      if (id == known_id) return std::string(known);
    }
  }
  if (page == usage_pages::button && id != 0)
    return std::string(kButtonPrefix) + std::to_string(id);
  std::array<char, 16> text{};
  std::snprintf(text.data(), text.size(), "0x%04x:0x%04x", page, id);
  return text.data();
}

}  // namespace hatchlight::hid
