#include "camera/camera_config.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>

#include <toml++/toml.h>

#include "mapping/toml_table_reader.h"

namespace hatchlight::camera {

namespace {

using mapping::SourceError;

using TableReader = mapping::TomlTableReader;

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
  auto text = mapping::read_source_file(path);
  if (!text) return text.error();
  return parse_camera_config(text.value(), path);
}

}  // namespace hatchlight::camera
