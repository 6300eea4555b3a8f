#pragma once
// Reads one TOML table's fields for the daemon's config files ([gpio.NAME], [hid.NAME],
// [evdev.NAME], [camera]); every error is a SourceError naming file, line and the dotted key.
// Header-only: its users already compile against toml++.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "mapping/source_error.h"

namespace hatchlight::mapping {

class TomlTableReader {
 public:
  TomlTableReader(const std::string& file, std::string prefix, const toml::table& table)
      : file_(file), prefix_(std::move(prefix)), table_(table) {}

  [[noreturn]] void fail(const toml::node* at, std::string_view field, const std::string& message) const {
    const toml::source_region& where = at ? at->source() : table_.source();
    throw SourceError{file_, static_cast<int>(where.begin.line),
                      prefix_ + (field.empty() ? "" : "." + std::string(field)), message};
  }

  void only(std::initializer_list<std::string_view> known) const {
    for (const auto& [name, node] : table_) {
      if (std::find(known.begin(), known.end(), name.str()) != known.end()) continue;
      std::string list;
      for (std::string_view field : known) list += (list.empty() ? "" : ", ") + std::string(field);
      fail(&node, name.str(), "unknown field (expected " + list + ")");
    }
  }

  std::optional<std::string> text(std::string_view field) const {
    const toml::node* node = table_.get(field);
    if (!node) return std::nullopt;
    const std::optional<std::string> value = node->value_exact<std::string>();
    if (!value || value->empty()) fail(node, field, "must be a non-empty string");
    return value;
  }

  std::optional<bool> boolean(std::string_view field) const {
    const toml::node* node = table_.get(field);
    if (!node) return std::nullopt;
    const toml::value<bool>* value = node->as_boolean();  // not value<bool>: no int conversion
    if (!value) fail(node, field, "must be true or false");
    return value->get();
  }

  std::optional<std::int64_t> integer(std::string_view field, std::int64_t lo, std::int64_t hi) const {
    const toml::node* node = table_.get(field);
    if (!node) return std::nullopt;
    const std::optional<std::int64_t> value = node->value_exact<std::int64_t>();
    if (!value || *value < lo || *value > hi) {
      fail(node, field, "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    return value;
  }

  // A finite number (integer or float) in [lo, hi]; `open_lo` excludes lo itself.
  std::optional<double> number(std::string_view field, double lo, double hi, bool open_lo = false) const {
    const toml::node* node = table_.get(field);
    if (!node) return std::nullopt;
    return number_at(*node, field, lo, hi, open_lo);
  }

  double number_at(const toml::node& node, std::string_view field, double lo, double hi, bool open_lo = false) const {
    std::optional<double> value;
    if (const auto* f = node.as_floating_point()) value = f->get();
    if (const auto* i = node.as_integer()) value = static_cast<double>(i->get());
    const bool inside = value && std::isfinite(*value) && (open_lo ? *value > lo : *value >= lo) && *value <= hi;
    if (!inside) {
      std::ostringstream range;
      range << (open_lo ? "(" : "[") << lo << ", " << hi << "]";
      fail(&node, field, "must be a number in " + range.str());
    }
    return *value;
  }

  std::int64_t required_integer(std::string_view field, std::int64_t lo, std::int64_t hi) const {
    const std::optional<std::int64_t> value = integer(field, lo, hi);
    if (!value) fail(nullptr, field, "missing");
    return *value;
  }

  const toml::table* subtable(std::string_view field) const {
    const toml::node* node = table_.get(field);
    if (!node) return nullptr;
    const toml::table* table = node->as_table();
    if (!table) fail(node, field, "expected a table, e.g. " + std::string(field) + " = { ... }");
    return table;
  }

  TomlTableReader nested(std::string_view field, const toml::table& table) const {
    return TomlTableReader(file_, prefix_ + "." + std::string(field), table);
  }

  const toml::table& table() const { return table_; }

 private:
  const std::string& file_;
  std::string prefix_;
  const toml::table& table_;
};

}  // namespace hatchlight::mapping
