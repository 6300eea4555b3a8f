#pragma once
// Reads the fields of one TOML table with every value checked; an error is ErrorT
// "PATH:LINE: SECTION.FIELD: message", and a field nobody read is an error too (a typo must
// not pass silently). Scene files and style files share it.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <toml++/toml.h>

namespace hatchlight::scene {

template <typename ErrorT>
class TomlFieldReader {
 public:
  TomlFieldReader(const std::string& path, const toml::table& table, std::string section)
      : path_(path), table_(table), section_(std::move(section)) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& field,
                         const std::string& message) const {
    const toml::source_region& where = node ? node->source() : table_.source();
    std::ostringstream out;
    out << path_ << ":" << where.begin.line << ": " << qualified(field) << ": " << message;
    throw ErrorT(out.str());
  }

  float number(const std::string& field, float fallback, float min, float max) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    std::optional<double> value = node->value<double>();
    if (!value) fail(node, field, "expected a number");
    if (!std::isfinite(*value) || *value < min || *value > max) {
      fail(node, field, "must be a finite number in [" + trim(min) + ", " + trim(max) + "]");
    }
    return float(*value);
  }

  int integer(const std::string& field, int fallback, int min, int max) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    std::optional<int64_t> value = node->value<int64_t>();
    if (!value || *value < min || *value > max) {
      fail(node, field, "expected an integer in [" + std::to_string(min) + ", " +
                            std::to_string(max) + "]");
    }
    return int(*value);
  }

  bool boolean(const std::string& field, bool fallback) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    std::optional<bool> value = node->value<bool>();
    if (!value) fail(node, field, "expected true or false");
    return *value;
  }

  std::string text(const std::string& field, const std::string& fallback) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    std::optional<std::string> value = node->value<std::string>();
    if (!value) fail(node, field, "expected a string");
    return *value;
  }

  glm::vec3 vec3(const std::string& field, glm::vec3 fallback, float limit_m = 1e6f) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    return xyz(*node, field, limit_m);
  }

  // An sRGB colour: [r, g, b], each in [0, 1].
  glm::vec3 colour(const std::string& field, glm::vec3 fallback) {
    const glm::vec3 value = vec3(field, fallback, 1.0f);
    if (glm::any(glm::lessThan(value, glm::vec3(0.0f)))) {
      fail(table_.get(field), field, "components must be in [0, 1]");
    }
    return value;
  }

  // [[x, y, z], ...]: at least one, at most max_count points.
  std::vector<glm::vec3> vec3_list(const std::string& field, size_t max_count, float limit_m) {
    const toml::node* node = take(field);
    const toml::array* array = node ? node->as_array() : nullptr;
    if (array == nullptr || array->empty() || array->size() > max_count) {
      fail(node, field, "expected 1 to " + std::to_string(max_count) + " points [x, y, z]");
    }
    std::vector<glm::vec3> points;
    for (const toml::node& item : *array) points.push_back(xyz(item, field, limit_m));
    return points;
  }

  // [[i, j, k], ...]: at least one triangle, at most max_count, every index < vertex_count.
  std::vector<std::array<uint32_t, 3>> index_triples(const std::string& field, size_t max_count,
                                                     size_t vertex_count) {
    const toml::node* node = take(field);
    const toml::array* array = node ? node->as_array() : nullptr;
    if (array == nullptr || array->empty() || array->size() > max_count) {
      fail(node, field, "expected 1 to " + std::to_string(max_count) + " triangles [i, j, k]");
    }
    std::vector<std::array<uint32_t, 3>> triangles;
    for (const toml::node& item : *array) {
      const toml::array* ijk = item.as_array();
      if (ijk == nullptr || ijk->size() != 3) fail(&item, field, "expected [i, j, k]");
      std::array<uint32_t, 3> triangle{};
      for (int i = 0; i < 3; ++i) {
        std::optional<int64_t> index = ijk->get(size_t(i))->value<int64_t>();
        if (!index || *index < 0 || size_t(*index) >= vertex_count) {
          fail(&item, field, "indices must be integers in [0, " + std::to_string(vertex_count - 1) + "]");
        }
        triangle[size_t(i)] = uint32_t(*index);
      }
      triangles.push_back(triangle);
    }
    return triangles;
  }

  // Every field of the table must have been read.
  void reject_unknown() const {
    for (const auto& [key, node] : table_) {
      if (!read_.contains(std::string(key.str()))) {
        fail(&node, std::string(key.str()), "unknown field");
      }
    }
  }

 private:
  const toml::node* take(const std::string& field) {
    read_.insert(field);
    return table_.get(field);
  }
  // [x, y, z] at `node`, each finite and within ±limit_m.
  glm::vec3 xyz(const toml::node& node, const std::string& field, float limit_m) {
    const toml::array* array = node.as_array();
    if (array == nullptr || array->size() != 3) fail(&node, field, "expected [x, y, z]");
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
      std::optional<double> value = array->get(size_t(i))->value<double>();
      if (!value || !std::isfinite(*value) || std::abs(*value) > limit_m) {
        fail(&node, field, "components must be finite numbers within ±" + trim(limit_m));
      }
      out[i] = float(*value);
    }
    return out;
  }
  std::string qualified(const std::string& field) const {
    return section_.empty() ? field : section_ + "." + field;
  }
  static std::string trim(float value) {
    std::ostringstream out;
    out << value;
    return out.str();
  }

  const std::string& path_;
  const toml::table& table_;
  std::string section_;
  std::set<std::string> read_;
};

}  // namespace hatchlight::scene
