#pragma once
// Free text as one token of a protocol line (a device's absence reason): percent-escaped, so it
// keeps every byte through a line whose tokens are split at spaces and whose status lists are
// split at commas. Bytes other than printable ASCII, and ' ', '%' and ',', become %XX
// (upper-case hex); everything else stays as it is, so the token stays readable.
#include <optional>
#include <string>
#include <string_view>

namespace hatchlight::control {

std::string escape_text(std::string_view text);
// The text that escape_text made `token` of; nullopt for a '%' not followed by two hex digits
// or a byte that escape_text escapes (so no text is longer escaped than it came).
std::optional<std::string> unescape_text(std::string_view token);

}  // namespace hatchlight::control
