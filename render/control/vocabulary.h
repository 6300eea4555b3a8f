#pragma once
// The control vocabulary: every key the renderer accepts, with its type, range, unit, default
// and help text. It is one table (vocabulary.cpp); the protocol, the state, `hatchlight ctl`
// and the input mapping all read it, so a key is added in exactly one place.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "control/util/result.h"

namespace hatchlight::control {

enum class ValueType { Float, Int, Bool, Enum };

// Float keys hold double, Int keys int64_t, Bool keys bool, Enum keys the choice's name.
using Value = std::variant<double, std::int64_t, bool, std::string>;

struct KeySpec {
  std::string_view key = {};  // "light.azimuth"
  ValueType type = ValueType::Float;
  std::string_view unit = {};  // "deg", "m", "texels", "px", or "" when unitless
  double min = 0.0;            // Float/Int: inclusive lower bound
  double max = 0.0;            // Float/Int: upper bound, inclusive unless max_exclusive
  bool max_exclusive = false;
  bool wraps = false;  // a mapping normalises values into [min, max) instead of clamping
  std::vector<std::string_view> choices = {};  // Enum: the allowed names, in cycling order
  // Enum: `choices` are the shipped names only; any choice name (is_choice_name) is accepted
  // here, and the renderer holds the key to the names it loaded (ControlState::limit_choices):
  // the styles are data (styles.toml), so the contract cannot list them.
  bool open_choices = false;
  Value default_value = {};
  std::string_view help = {};
};

// All keys, in a stable order (the order of full-state encodings).
const std::vector<KeySpec>& vocabulary();

// nullptr when `key` is not in the vocabulary.
const KeySpec* find_key(std::string_view key);

std::string_view type_name(ValueType type);

// A name an open Enum key may take: 1 to 32 of a-z, 0-9, '_' and '-', starting with a letter.
bool is_choice_name(std::string_view name);

// Parses the textual form of a value for `spec` (type, range, finiteness checked).
// Errors name spec.key as the field.
Result<Value> parse_value(const KeySpec& spec, std::string_view text);

// Checks an already-typed value against `spec`; std::nullopt when acceptable.
std::optional<Error> check_value(const KeySpec& spec, const Value& value);

// Canonical text of a value: shortest round-trip decimal for floats, true/false for bools.
// parse_value(spec, format_value(v)) == v for every acceptable v.
std::string format_value(const Value& value);

// Human-readable range, e.g. "[0, 360)" or "pcf|map|..." — used in error messages and help.
std::string describe_range(const KeySpec& spec);

}  // namespace hatchlight::control
