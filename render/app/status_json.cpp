#include "app/status_json.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

namespace hatchlight::app {
namespace {

// The value as a JSON number when the whole of it is one: integers stay integers, so a frame
// count of 2^53 + 1 is not rounded.
std::optional<nlohmann::ordered_json> as_number(const std::string& value) {
  const char* begin = value.data();
  const char* end = begin + value.size();
  std::int64_t integer = 0;
  if (auto [ptr, ec] = std::from_chars(begin, end, integer); ec == std::errc() && ptr == end) {
    return nlohmann::ordered_json(integer);
  }
  double real = 0;
  if (auto [ptr, ec] = std::from_chars(begin, end, real);
      ec == std::errc() && ptr == end && std::isfinite(real)) {
    return nlohmann::ordered_json(real);
  }
  return std::nullopt;
}

}  // namespace

std::string status_json(const std::vector<control::ReplyField>& fields) {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  for (const control::ReplyField& field : fields) {
    object[field.key] = as_number(field.value).value_or(nlohmann::ordered_json(field.value));
  }
  return object.dump();
}

}  // namespace hatchlight::app
