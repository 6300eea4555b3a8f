#include "camera/camera_config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <toml++/toml.h>

namespace hatchlight::camera {

namespace {

using mapping::SourceError;

// Reads one table's fields; every error names file, line and the dotted key.
class TableReader {
 public:
  TableReader(const std::string& file, std::string prefix, const toml::table& table)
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
    const toml::value<bool>* value = node->as_boolean();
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

  const toml::table* subtable(std::string_view field) const {
    const toml::node* node = table_.get(field);
    if (!node) return nullptr;
    const toml::table* table = node->as_table();
    if (!table) fail(node, field, "expected a table, e.g. " + std::string(field) + " = { ... }");
    return table;
  }

  TableReader nested(std::string_view field, const toml::table& table) const {
    return TableReader(file_, prefix_ + "." + std::string(field), table);
  }

  const toml::table& table() const { return table_; }

 private:
  const std::string& file_;
  std::string prefix_;
  const toml::table& table_;
};

constexpr double kMaxFocalPx = 100'000.0;
constexpr int kMaxSidePx = 4096;

void read_tracker(const TableReader& reader, TrackerConfig& tracker) {
  reader.only({"blur_sigma_px", "absolute_threshold", "relative_threshold", "min_area_px", "max_area_px",
               "smoothing_time_constant_ms", "frames_to_switch_on", "frames_to_switch_off"});
  tracker.blur_sigma_px = reader.number("blur_sigma_px", 0.0, 20.0).value_or(tracker.blur_sigma_px);
  tracker.absolute_threshold = static_cast<int>(reader.integer("absolute_threshold", 0, 254).value_or(tracker.absolute_threshold));
  tracker.relative_threshold = reader.number("relative_threshold", 0.0, 1.0).value_or(tracker.relative_threshold);
  tracker.min_area_px = static_cast<int>(reader.integer("min_area_px", 1, kMaxSidePx * kMaxSidePx).value_or(tracker.min_area_px));
  tracker.max_area_px = static_cast<int>(reader.integer("max_area_px", 1, kMaxSidePx * kMaxSidePx).value_or(tracker.max_area_px));
  if (tracker.max_area_px < tracker.min_area_px) {
    reader.fail(reader.table().get("max_area_px"), "max_area_px", "must be at least min_area_px");
  }
  tracker.smoothing_time_constant_ms =
      reader.number("smoothing_time_constant_ms", 0.0, 10'000.0).value_or(tracker.smoothing_time_constant_ms);
  tracker.frames_to_switch_on = static_cast<int>(reader.integer("frames_to_switch_on", 1, 1000).value_or(tracker.frames_to_switch_on));
  tracker.frames_to_switch_off = static_cast<int>(reader.integer("frames_to_switch_off", 1, 1000).value_or(tracker.frames_to_switch_off));
}

CameraConfig read_camera(const TableReader& reader) {
  reader.only({"enabled", "source", "camera_id", "path", "loop", "width", "height", "frames_per_s", "intrinsics",
               "pose", "tracker", "azimuth_input", "elevation_input", "loss_timeout_ms", "synthetic_gap_s"});
  CameraConfig config;
  config.line = static_cast<int>(reader.table().source().begin.line);
  config.enabled = reader.boolean("enabled").value_or(false);
  const std::string source = reader.text("source").value_or("libcamera");
  if (source == "libcamera") {
    config.source = CameraConfig::Source::Libcamera;
  } else if (source == "file") {
    config.source = CameraConfig::Source::File;
  } else if (source == "synthetic") {
    config.source = CameraConfig::Source::Synthetic;
  } else {
    reader.fail(reader.table().get("source"), "source", "'" + source + "' is not one of libcamera, file, synthetic");
  }
  config.camera_id = reader.text("camera_id").value_or("");
  config.path = reader.text("path").value_or("");
  if (config.source == CameraConfig::Source::File && config.path.empty()) {
    reader.fail(nullptr, "path", "missing: source = \"file\" needs the video or image sequence to play");
  }
  config.loop = reader.boolean("loop").value_or(true);
  config.width_px = static_cast<int>(reader.integer("width", 16, kMaxSidePx).value_or(config.width_px));
  config.height_px = static_cast<int>(reader.integer("height", 16, kMaxSidePx).value_or(config.height_px));
  config.frames_per_s = reader.number("frames_per_s", 0.0, 1000.0, true);

  // Without intrinsics: a ~65° horizontal field of view centred on the frame.
  config.intrinsics = {0.78 * config.width_px, 0.78 * config.width_px, 0.5 * config.width_px, 0.5 * config.height_px};
  if (const toml::table* table = reader.subtable("intrinsics")) {
    const TableReader intrinsics = reader.nested("intrinsics", *table);
    intrinsics.only({"fx", "fy", "cx", "cy"});
    config.intrinsics.fx_px = intrinsics.number("fx", 0.0, kMaxFocalPx, true).value_or(config.intrinsics.fx_px);
    config.intrinsics.fy_px = intrinsics.number("fy", 0.0, kMaxFocalPx, true).value_or(config.intrinsics.fy_px);
    config.intrinsics.cx_px = intrinsics.number("cx", -kMaxSidePx, 2.0 * kMaxSidePx).value_or(config.intrinsics.cx_px);
    config.intrinsics.cy_px = intrinsics.number("cy", -kMaxSidePx, 2.0 * kMaxSidePx).value_or(config.intrinsics.cy_px);
  }
  if (const toml::table* table = reader.subtable("pose")) {
    const TableReader pose = reader.nested("pose", *table);
    pose.only({"yaw", "pitch", "roll"});
    config.pose.yaw_deg = pose.number("yaw", -360.0, 360.0).value_or(0.0);
    // Straight up or down leaves "image right" undefined for the yaw convention.
    config.pose.pitch_deg = pose.number("pitch", -89.0, 89.0).value_or(0.0);
    config.pose.roll_deg = pose.number("roll", -180.0, 180.0).value_or(0.0);
  }
  if (const toml::table* table = reader.subtable("tracker")) read_tracker(reader.nested("tracker", *table), config.tracker);
  config.azimuth_input = reader.text("azimuth_input").value_or(config.azimuth_input);
  config.elevation_input = reader.text("elevation_input").value_or(config.elevation_input);
  if (config.azimuth_input == config.elevation_input) {
    reader.fail(reader.table().get("elevation_input"), "elevation_input", "must differ from azimuth_input");
  }
  config.loss_timeout_ms = static_cast<int>(reader.integer("loss_timeout_ms", 50, 60'000).value_or(config.loss_timeout_ms));
  if (const toml::node* node = reader.table().get("synthetic_gap_s")) {
    const toml::array* pair = node->as_array();
    if (!pair || pair->size() != 2) reader.fail(node, "synthetic_gap_s", "expected [from, to] in seconds");
    config.synthetic_gap_from_s = reader.number_at(*pair->get(0), "synthetic_gap_s", 0.0, 86'400.0);
    config.synthetic_gap_to_s = reader.number_at(*pair->get(1), "synthetic_gap_s", 0.0, 86'400.0);
    if (*config.synthetic_gap_to_s <= *config.synthetic_gap_from_s) {
      reader.fail(node, "synthetic_gap_s", "the end must come after the start");
    }
  }
  return config;
}

}  // namespace

control::Result<CameraConfig, SourceError> parse_camera_config(std::string_view toml_text, const std::string& file) {
  try {
    const toml::table root = toml::parse(toml_text, file);
    const toml::node* node = root.get("camera");
    if (!node) return CameraConfig{};
    const toml::table* table = node->as_table();
    if (!table) throw SourceError{file, static_cast<int>(node->source().begin.line), "camera", "expected a table"};
    return read_camera(TableReader(file, "camera", *table));
  } catch (const toml::parse_error& error) {
    return SourceError{file, static_cast<int>(error.source().begin.line), "", std::string(error.description())};
  } catch (const SourceError& error) {
    return error;
  }
}

control::Result<CameraConfig, SourceError> load_camera_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return SourceError{path, 0, "", "cannot open"};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_camera_config(text.str(), path);
}

}  // namespace hatchlight::camera
