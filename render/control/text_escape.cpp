#include "control/text_escape.h"

namespace hatchlight::control {

namespace {

constexpr char kHexDigits[] = "0123456789ABCDEF";

bool kept_as_is(char c) { return c > 0x20 && c <= 0x7e && c != '%' && c != ','; }

std::optional<int> hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return std::nullopt;
}

}  // namespace

std::string escape_text(std::string_view text) {
  std::string token;
  token.reserve(text.size());
  for (char c : text) {
    if (kept_as_is(c)) {
      token += c;
      continue;
    }
    const auto byte = static_cast<unsigned char>(c);
    token += '%';
    token += kHexDigits[byte >> 4];
    token += kHexDigits[byte & 0xFu];
  }
  return token;
}

std::optional<std::string> unescape_text(std::string_view token) {
  std::string text;
  text.reserve(token.size());
  for (std::size_t i = 0; i < token.size(); ++i) {
    if (token[i] != '%') {
      if (!kept_as_is(token[i])) return std::nullopt;
      text += token[i];
      continue;
    }
    const std::optional<int> high = i + 1 < token.size() ? hex_value(token[i + 1]) : std::nullopt;
    const std::optional<int> low = i + 2 < token.size() ? hex_value(token[i + 2]) : std::nullopt;
    if (!high || !low) return std::nullopt;
    text += static_cast<char>((*high << 4) | *low);
    i += 2;
  }
  return text;
}

}  // namespace hatchlight::control
