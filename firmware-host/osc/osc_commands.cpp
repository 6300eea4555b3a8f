#include "osc/osc_commands.h"

#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

namespace hatchlight::osc {

namespace {

using control::Error;
using control::KeySpec;
using control::Result;
using control::Value;
using control::ValueType;

std::string argument_field(std::size_t index) { return fmt::format("argument {}", index + 1); }

// The argument as a number, when it is one (i, h, f, d).
std::optional<double> as_number(const OscArgument& argument) {
  if (const auto* v = std::get_if<std::int32_t>(&argument)) return *v;
  if (const auto* v = std::get_if<std::int64_t>(&argument)) return static_cast<double>(*v);
  if (const auto* v = std::get_if<float>(&argument)) return *v;
  if (const auto* v = std::get_if<double>(&argument)) return *v;
  return std::nullopt;
}

std::optional<std::int64_t> as_integer(const OscArgument& argument) {
  if (const auto* v = std::get_if<std::int32_t>(&argument)) return *v;
  if (const auto* v = std::get_if<std::int64_t>(&argument)) return *v;
  return std::nullopt;
}

// The value `argument` carries for `spec`, before the vocabulary's range check.
std::optional<Value> coerce(const KeySpec& spec, const OscArgument& argument) {
  switch (spec.type) {
    case ValueType::Float:
      if (std::optional<double> number = as_number(argument)) return Value{*number};
      return std::nullopt;
    case ValueType::Int: {
      if (std::optional<std::int64_t> integer = as_integer(argument)) return Value{*integer};
      // A whole number sent as f or d (many OSC surfaces send only floats); 2^53 bounds the
      // doubles that are exact integers, far beyond any key's range, which check_value applies.
      constexpr double kExactIntegerLimit = 9007199254740992.0;
      const std::optional<double> number = as_number(argument);
      if (!number || !std::isfinite(*number) || std::trunc(*number) != *number ||
          std::fabs(*number) > kExactIntegerLimit) {
        return std::nullopt;
      }
      return Value{static_cast<std::int64_t>(*number)};
    }
    case ValueType::Bool:
      if (const auto* v = std::get_if<bool>(&argument)) return Value{*v};
      if (std::optional<std::int64_t> integer = as_integer(argument);
          integer && (*integer == 0 || *integer == 1)) {
        return Value{*integer == 1};
      }
      return std::nullopt;
    case ValueType::Enum:
      if (const auto* v = std::get_if<std::string>(&argument)) return Value{*v};
      return std::nullopt;
  }
  return std::nullopt;
}

std::string_view accepted_tags(ValueType type) {
  switch (type) {
    case ValueType::Float:
      return "i, h, f or d";
    case ValueType::Int:
      return "i, h, or a whole f or d";
    case ValueType::Bool:
      return "T, F, or i 0 or 1";
    case ValueType::Enum:
      return "s";
  }
  return "?";
}

// `argument` checked as `spec`'s value: its OSC type first, then the vocabulary's range.
Result<control::Assignment> assignment(const KeySpec& spec, const OscArgument& argument) {
  const std::string key(spec.key);
  std::optional<Value> value = coerce(spec, argument);
  if (!value) {
    return Error{key, fmt::format("expected {} {} (OSC {}), got OSC type '{}'",
                                  control::type_name(spec.type), control::describe_range(spec),
                                  accepted_tags(spec.type), type_tag(argument))};
  }
  if (std::optional<Error> error = control::check_value(spec, *value)) return *error;
  return control::Assignment{key, std::move(*value)};
}

// The key an argument names (for /hatchlight/set and /hatchlight/get).
Result<const KeySpec*> key_argument(const OscArgument& argument, std::size_t index) {
  const auto* name = std::get_if<std::string>(&argument);
  if (!name) {
    return Error{argument_field(index),
                 fmt::format("expected a key as OSC type 's', got '{}'", type_tag(argument))};
  }
  const KeySpec* spec = control::find_key(*name);
  if (!spec) return Error{*name, "unknown key"};
  return spec;
}

Result<OscCommand> set_pairs(const OscMessage& message) {
  const std::vector<OscArgument>& arguments = message.arguments;
  if (arguments.empty() || arguments.size() % 2 != 0) {
    return Error{"arguments",
                 fmt::format("expected KEY VALUE pairs, got {} argument(s)", arguments.size())};
  }
  SetCommand set;
  for (std::size_t i = 0; i < arguments.size(); i += 2) {
    Result<const KeySpec*> spec = key_argument(arguments[i], i);
    if (!spec) return spec.error();
    Result<control::Assignment> pair = assignment(*spec.value(), arguments[i + 1]);
    if (!pair) return pair.error();
    set.update.push_back(std::move(pair).value());
  }
  return OscCommand{std::move(set)};
}

// "/hatchlight/light/azimuth" -> "light.azimuth"; empty when the address is not under the prefix
// or spells the key with a '.' (one address per key).
std::string key_of_address(std::string_view address) {
  if (!address.starts_with(kAddressPrefix) || address.find('.') != std::string_view::npos) {
    return {};
  }
  std::string key(address.substr(kAddressPrefix.size()));
  for (char& c : key) {
    if (c == '/') c = '.';
  }
  return key;
}

}  // namespace

Result<OscCommand> interpret(const OscMessage& message) {
  const std::string_view address = message.address;
  if (address == kSetAddress) return set_pairs(message);
  if (address == kGetAddress || address == kStatusAddress) {
    const std::size_t wanted = address == kGetAddress ? 1 : 0;
    if (message.arguments.size() != wanted) {
      return Error{"arguments", fmt::format("{} takes {} argument(s), got {}", address, wanted,
                                            message.arguments.size())};
    }
    if (address == kStatusAddress) return OscCommand{StatusCommand{}};
    Result<const KeySpec*> spec = key_argument(message.arguments[0], 0);
    if (!spec) return spec.error();
    return OscCommand{GetCommand{spec.value()}};
  }
  const std::string key = key_of_address(address);
  const KeySpec* spec = key.empty() ? nullptr : control::find_key(key);
  if (!spec) {
    return Error{"address",
                 fmt::format("unknown address (expected {}, {}, {} or {}KEY with '/' for '.')",
                             kSetAddress, kGetAddress, kStatusAddress, kAddressPrefix)};
  }
  if (message.arguments.size() != 1) {
    return Error{key,
                 fmt::format("expected one value, got {} argument(s)", message.arguments.size())};
  }
  Result<control::Assignment> pair = assignment(*spec, message.arguments[0]);
  if (!pair) return pair.error();
  return OscCommand{SetCommand{{std::move(pair).value()}}};
}

OscArgument to_argument(const KeySpec& spec, const Value& value) {
  switch (spec.type) {
    case ValueType::Float:
      return static_cast<float>(std::get<double>(value));
    case ValueType::Int: {
      const std::int64_t integer = std::get<std::int64_t>(value);
      if (integer >= std::numeric_limits<std::int32_t>::min() &&
          integer <= std::numeric_limits<std::int32_t>::max()) {
        return static_cast<std::int32_t>(integer);
      }
      return integer;
    }
    case ValueType::Bool:
      return std::get<bool>(value);
    case ValueType::Enum:
      return std::get<std::string>(value);
  }
  return std::string(control::format_value(value));
}

std::string printable(std::string_view text) {
  // A datagram is anyone's bytes: cut and escaped before it reaches the journal.
  constexpr std::size_t kMaxLoggedChars = 120;
  std::string out;
  for (const char c : text.substr(0, kMaxLoggedChars)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      out += fmt::format("\\x{:02x}", byte);
    }
  }
  if (text.size() > kMaxLoggedChars) out += "...";
  return out;
}

std::string describe_rejection(std::string_view sender, std::string_view address,
                               const Error& error) {
  return fmt::format("osc: {} {}: {}: {}", sender,
                     address.empty() ? "(no address)" : printable(address), printable(error.field),
                     printable(error.message));
}

}  // namespace hatchlight::osc
