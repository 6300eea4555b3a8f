#pragma once
// The one TOML reader of both programs: scene and style files and hatchlight.toml in the
// renderer; inputd.toml's [input.*], device tables, [camera] and [mqtt] in the daemon. A
// TomlReader reads one table: every value is checked for its type and its Range, and every error
// is a SourceError naming file, line and dotted field. A field that nobody asked for is an error
// too (reject_unknown): a typo must not pass silently.
//
// The readers take the value's variable and leave it alone when the field is absent, so a
// struct's defaults stay the defaults: `fields.number("fov_y_deg", kFovYDeg, camera.fov_y_deg)`.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <glm/vec3.hpp>
#include <toml++/toml.h>

#include "control/util/result.h"
#include "control/util/source_error.h"

namespace hatchlight::util {

// [min, max], or (min, max] with open_min. A file names each field's Range once, as a constant.
template <class T>
struct Range {
  T min;
  T max;
  bool open_min = false;  // numbers only
};

// Any finite number: "must be a finite number".
inline constexpr Range<double> kAnyFiniteNumber{-std::numeric_limits<double>::infinity(),
                                                std::numeric_limits<double>::infinity()};

// How errors are worded. The renderer's files and the daemon's grew their own words, which the
// tests and installers' notes quote; the checks behind the words are the same.
struct Wording {
  std::string_view verb;               // "expected" or "must be" ("... true or false")
  std::string_view number_range_verb;  // for a number outside its range
  bool dotted_integer_ranges;          // "an integer in 1..65535" rather than "in [1, 65535]"
  bool lists_known_fields;             // "unknown field (expected a, b)"
};
// Scene and style files: "expected an integer in [3, 4096]", "must be a number in [1, 170]".
inline constexpr Wording kSceneWording{"expected", "must be", false, false};
// hatchlight.toml: "expected a number in [0, 1440]".
inline constexpr Wording kSettingsWording{"expected", "expected", false, false};
// inputd.toml and [mqtt]: "must be an integer in 1..65535", "unknown field (expected a, b)".
inline constexpr Wording kDaemonWording{"must be", "must be", true, true};

class TomlReader {
 public:
  // `section`: the table's dotted name in errors ("camera", "object[2]"; "" for the root).
  TomlReader(std::string file, std::string section, const toml::table& table,
             const Wording& wording);

  // Throws SourceError at `at`'s line (nullptr: the table's own) for section.field.
  [[noreturn]] void fail(const toml::node* at, std::string_view field,
                         const std::string& message) const;

  // The field's node, nullptr when absent; either way the field is now a known one.
  const toml::node* node(std::string_view field) const;

  // Each reads the field into `value` if present (and says whether it was); an integer is a
  // number, a number is not an integer, and 0 or 1 is no boolean.
  template <class T>
  bool number(std::string_view field, const Range<T>& range, T& value) const;
  template <class T>
  bool integer(std::string_view field, const Range<T>& range, T& value) const;
  bool boolean(std::string_view field, bool& value) const;
  bool text(std::string_view field, std::string& value) const;
  bool non_empty_text(std::string_view field, std::string& value) const;
  // [x, y, z], each component finite and within ±limit.
  bool vec3(std::string_view field, float limit, glm::vec3& value) const;
  // An sRGB colour [r, g, b], each in [0, 1].
  bool colour(std::string_view field, glm::vec3& value) const;
  // The field's table as a reader of its own (section "camera.pose"); nullopt when absent.
  std::optional<TomlReader> section(std::string_view field) const;

  // One element of an array field, e.g. an end of `range = [low, high]`.
  double number_at(const toml::node& node, std::string_view field,
                   const Range<double>& range) const;
  glm::vec3 vec3_at(const toml::node& node, std::string_view field, float limit) const;

  // Fails at the first field that no reader asked for.
  void reject_unknown() const;

  const toml::table& table() const { return *table_; }

 private:
  std::int64_t integer_at(const toml::node& node, std::string_view field,
                          const Range<std::int64_t>& range) const;
  std::string qualified(std::string_view field) const;

  std::string file_;
  std::string section_;
  const toml::table* table_;
  const Wording* wording_;
  mutable std::vector<std::string> known_;  // the fields asked for, in order
};

template <class T>
bool TomlReader::number(std::string_view field, const Range<T>& range, T& value) const {
  static_assert(std::is_floating_point_v<T>);
  const toml::node* at = node(field);
  if (at == nullptr) return false;
  value = static_cast<T>(number_at(*at, field, {range.min, range.max, range.open_min}));
  return true;
}

template <class T>
bool TomlReader::integer(std::string_view field, const Range<T>& range, T& value) const {
  static_assert(std::is_integral_v<T>);
  const toml::node* at = node(field);
  if (at == nullptr) return false;
  value =
      static_cast<T>(integer_at(*at, field, {std::int64_t(range.min), std::int64_t(range.max)}));
  return true;
}

// hatchlight.toml, inputd.toml (and the device, camera and [mqtt] tables in it), styles.toml:
// written by hand, a few kilobytes each. 4 MB is a thousand times that and still keeps a wrong
// path (a log, a video) from being read into memory; a bigger file is refused unread.
inline constexpr std::size_t kMaxSettingsFileBytes = 4'000'000;

// Parses TOML text; a syntax error is a SourceError at its line.
toml::table parse_toml(std::string_view text, const std::string& file);
// The same for a file, read by read_input_file (control/util/input_file.h): a directory, FIFO,
// device node, missing file or one over `max_bytes` is a SourceError at line 0 naming the path.
// `what` names the kind of file in that error ("a settings file").
toml::table parse_toml_file(const std::string& path, std::size_t max_bytes, std::string_view what);
// parse_toml_file for a settings file (kMaxSettingsFileBytes).
toml::table parse_settings_file(const std::string& path);

// `read()`, with a SourceError it throws rethrown as ErrorT(describe()): for the loaders that
// report by exception (SceneError, StyleError, ConfigError).
template <class ErrorT, class Read>
auto rethrow_as(Read&& read) {
  try {
    return read();
  } catch (const SourceError& error) {
    throw ErrorT(error.describe());
  }
}

// `read()`'s value, or the SourceError it threw: for the loaders that return a Result.
template <class Read>
auto as_result(Read&& read) -> control::Result<std::invoke_result_t<Read&>, SourceError> {
  try {
    return read();
  } catch (const SourceError& error) {
    return error;
  }
}

}  // namespace hatchlight::util
