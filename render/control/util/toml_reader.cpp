#include "control/util/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "control/util/input_file.h"

namespace hatchlight::util {
namespace {

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// "a number in [0, 1]", "a number in (0, 1000]" or, unbounded, "a finite number".
std::string number_noun(const Range<double>& range) {
  if (std::isinf(range.min) && std::isinf(range.max)) return "a finite number";
  return "a number in " + std::string(range.open_min ? "(" : "[") + number_text(range.min) + ", " +
         number_text(range.max) + "]";
}

}  // namespace

TomlReader::TomlReader(std::string file, std::string section, const toml::table& table,
                       const Wording& wording)
    : file_(std::move(file)), section_(std::move(section)), table_(&table), wording_(&wording) {}

void TomlReader::fail(const toml::node* at, std::string_view field,
                      const std::string& message) const {
  const toml::source_region& where = at != nullptr ? at->source() : table_->source();
  throw SourceError{file_, static_cast<int>(where.begin.line), qualified(field), message};
}

const toml::node* TomlReader::node(std::string_view field) const {
  if (std::find(known_.begin(), known_.end(), field) == known_.end()) known_.emplace_back(field);
  return table_->get(field);
}

bool TomlReader::boolean(std::string_view field, bool& value) const {
  const toml::node* at = node(field);
  if (at == nullptr) return false;
  const toml::value<bool>* flag = at->as_boolean();  // not value<bool>(): that takes integers
  if (flag == nullptr) fail(at, field, std::string(wording_->verb) + " true or false");
  value = flag->get();
  return true;
}

bool TomlReader::text(std::string_view field, std::string& value) const {
  const toml::node* at = node(field);
  if (at == nullptr) return false;
  std::optional<std::string> string = at->value_exact<std::string>();
  if (!string) fail(at, field, std::string(wording_->verb) + " a string");
  value = std::move(*string);
  return true;
}

bool TomlReader::non_empty_text(std::string_view field, std::string& value) const {
  const toml::node* at = node(field);
  if (at == nullptr) return false;
  std::optional<std::string> string = at->value_exact<std::string>();
  if (!string || string->empty())
    fail(at, field, std::string(wording_->verb) + " a non-empty string");
  value = std::move(*string);
  return true;
}

bool TomlReader::vec3(std::string_view field, float limit, glm::vec3& value) const {
  const toml::node* at = node(field);
  if (at == nullptr) return false;
  value = vec3_at(*at, field, limit);
  return true;
}

bool TomlReader::colour(std::string_view field, glm::vec3& value) const {
  if (!vec3(field, 1.0f, value)) return false;
  if (value.r < 0.0f || value.g < 0.0f || value.b < 0.0f) {
    fail(table_->get(field), field, "components must be in [0, 1]");
  }
  return true;
}

std::optional<TomlReader> TomlReader::section(std::string_view field) const {
  const toml::node* at = node(field);
  if (at == nullptr) return std::nullopt;
  const toml::table* table = at->as_table();
  if (table == nullptr) fail(at, field, "expected a table");
  return TomlReader(file_, qualified(field), *table, *wording_);
}

double TomlReader::number_at(const toml::node& node, std::string_view field,
                             const Range<double>& range) const {
  std::optional<double> value;
  if (node.is_number()) value = node.value<double>();  // an integer converts
  if (!value) fail(&node, field, std::string(wording_->verb) + " " + number_noun(range));
  const bool inside = std::isfinite(*value) && *value <= range.max &&
                      (range.open_min ? *value > range.min : *value >= range.min);
  if (!inside)
    fail(&node, field, std::string(wording_->number_range_verb) + " " + number_noun(range));
  return *value;
}

std::int64_t TomlReader::integer_at(const toml::node& node, std::string_view field,
                                    const Range<std::int64_t>& range) const {
  const std::optional<std::int64_t> value = node.value_exact<std::int64_t>();
  if (!value || *value < range.min || *value > range.max) {
    const std::string min = std::to_string(range.min), max = std::to_string(range.max);
    const std::string bounds =
        wording_->dotted_integer_ranges ? min + ".." + max : "[" + min + ", " + max + "]";
    fail(&node, field, std::string(wording_->verb) + " an integer in " + bounds);
  }
  return *value;
}

glm::vec3 TomlReader::vec3_at(const toml::node& node, std::string_view field, float limit) const {
  const toml::array* array = node.as_array();
  if (array == nullptr || array->size() != 3) fail(&node, field, "expected [x, y, z]");
  glm::vec3 xyz;
  for (int i = 0; i < 3; ++i) {
    const toml::node& component = *array->get(size_t(i));
    const std::optional<double> value =
        component.is_number() ? component.value<double>() : std::nullopt;
    if (!value || !std::isfinite(*value) || std::abs(*value) > limit) {
      fail(&node, field, "components must be finite numbers within ±" + number_text(limit));
    }
    xyz[i] = float(*value);
  }
  return xyz;
}

void TomlReader::reject_unknown() const {
  for (const auto& [key, value] : *table_) {
    if (std::find(known_.begin(), known_.end(), key.str()) != known_.end()) continue;
    std::string message = "unknown field";
    if (wording_->lists_known_fields && !known_.empty()) {
      std::string list;
      for (const std::string& field : known_) list += (list.empty() ? "" : ", ") + field;
      message += " (expected " + list + ")";
    }
    fail(&value, key.str(), message);
  }
}

std::string TomlReader::qualified(std::string_view field) const {
  if (section_.empty()) return std::string(field);
  if (field.empty()) return section_;
  return section_ + "." + std::string(field);
}

toml::table parse_toml(std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& error) {
    throw SourceError{file, static_cast<int>(error.source().begin.line), "",
                      std::string(error.description())};
  }
}

toml::table parse_toml_file(const std::string& path, std::size_t max_bytes, std::string_view what) {
  const control::Result<std::string, SourceError> text = read_input_file(path, max_bytes, what);
  if (!text) throw text.error();
  return parse_toml(text.value(), path);
}

toml::table parse_settings_file(const std::string& path) {
  return parse_toml_file(path, kMaxSettingsFileBytes, "a settings file");
}

}  // namespace hatchlight::util
