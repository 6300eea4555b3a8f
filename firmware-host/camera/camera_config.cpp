#include "camera/camera_config.h"

#include "control/util/input_file.h"
#include "control/util/toml_reader.h"

namespace hatchlight::camera {

namespace {

using mapping::SourceError;
using util::Range;
using util::TomlReader;

constexpr double kMaxFocalPx = 100'000.0;
constexpr int kMaxSidePx = 4096;
constexpr Range<int> kSidePx{16, kMaxSidePx};
constexpr Range<int> kAreaPx{1, kMaxSidePx* kMaxSidePx};
constexpr Range<int> kFramesToSwitch{1, 1000};
constexpr Range<double> kFocalPx{0.0, kMaxFocalPx, true};
constexpr Range<double> kPrincipalPointPx{-kMaxSidePx, 2.0 * kMaxSidePx};
constexpr Range<double> kGapS{0.0, 86'400.0};

void read_tracker(const TomlReader& fields, TrackerConfig& tracker) {
  fields.number("blur_sigma_px", Range<double>{0.0, 20.0}, tracker.blur_sigma_px);
  fields.integer("absolute_threshold", Range<int>{0, 254}, tracker.absolute_threshold);
  fields.number("relative_threshold", Range<double>{0.0, 1.0}, tracker.relative_threshold);
  fields.integer("min_area_px", kAreaPx, tracker.min_area_px);
  if (fields.integer("max_area_px", kAreaPx, tracker.max_area_px) &&
      tracker.max_area_px < tracker.min_area_px) {
    fields.fail(fields.node("max_area_px"), "max_area_px", "must be at least min_area_px");
  }
  fields.number("smoothing_time_constant_ms", Range<double>{0.0, 10'000.0},
                tracker.smoothing_time_constant_ms);
  fields.integer("frames_to_switch_on", kFramesToSwitch, tracker.frames_to_switch_on);
  fields.integer("frames_to_switch_off", kFramesToSwitch, tracker.frames_to_switch_off);
  fields.reject_unknown();
}

CameraConfig read_camera(const TomlReader& fields) {
  CameraConfig config;
  config.line = static_cast<int>(fields.table().source().begin.line);
  fields.boolean("enabled", config.enabled);
  std::string source = "libcamera";
  fields.non_empty_text("source", source);
  if (source == "libcamera") {
    config.source = CameraConfig::Source::Libcamera;
  } else if (source == "file") {
    config.source = CameraConfig::Source::File;
  } else if (source == "synthetic") {
    config.source = CameraConfig::Source::Synthetic;
  } else {
    fields.fail(fields.node("source"), "source",
                "'" + source + "' is not one of libcamera, file, synthetic");
  }
  fields.non_empty_text("camera_id", config.camera_id);
  fields.non_empty_text("path", config.path);
  if (config.source == CameraConfig::Source::File && config.path.empty()) {
    fields.fail(nullptr, "path",
                "missing: source = \"file\" needs the video or image sequence to play");
  }
  fields.boolean("loop", config.loop);
  fields.integer("width", kSidePx, config.width_px);
  fields.integer("height", kSidePx, config.height_px);
  if (double frames_per_s = 0.0;
      fields.number("frames_per_s", Range<double>{0.0, 1000.0, true}, frames_per_s)) {
    config.frames_per_s = frames_per_s;
  }

  // Without intrinsics: a ~65° horizontal field of view centred on the frame.
  config.intrinsics = {0.78 * config.width_px, 0.78 * config.width_px, 0.5 * config.width_px,
                       0.5 * config.height_px};
  if (const std::optional<TomlReader> intrinsics = fields.section("intrinsics")) {
    intrinsics->number("fx", kFocalPx, config.intrinsics.fx_px);
    intrinsics->number("fy", kFocalPx, config.intrinsics.fy_px);
    intrinsics->number("cx", kPrincipalPointPx, config.intrinsics.cx_px);
    intrinsics->number("cy", kPrincipalPointPx, config.intrinsics.cy_px);
    intrinsics->reject_unknown();
  }
  if (const std::optional<TomlReader> pose = fields.section("pose")) {
    pose->number("yaw", Range<double>{-360.0, 360.0}, config.pose.yaw_deg);
    // Straight up or down leaves "image right" undefined for the yaw convention.
    pose->number("pitch", Range<double>{-89.0, 89.0}, config.pose.pitch_deg);
    pose->number("roll", Range<double>{-180.0, 180.0}, config.pose.roll_deg);
    pose->reject_unknown();
  }
  if (const std::optional<TomlReader> tracker = fields.section("tracker")) {
    read_tracker(*tracker, config.tracker);
  }
  fields.non_empty_text("azimuth_input", config.azimuth_input);
  fields.non_empty_text("elevation_input", config.elevation_input);
  if (config.azimuth_input == config.elevation_input) {
    fields.fail(fields.node("elevation_input"), "elevation_input",
                "must differ from azimuth_input");
  }
  fields.integer("loss_timeout_ms", Range<int>{50, 60'000}, config.loss_timeout_ms);
  if (const toml::node* node = fields.node("synthetic_gap_s")) {
    const toml::array* pair = node->as_array();
    if (!pair || pair->size() != 2)
      fields.fail(node, "synthetic_gap_s", "expected [from, to] in seconds");
    config.synthetic_gap_from_s = fields.number_at(*pair->get(0), "synthetic_gap_s", kGapS);
    config.synthetic_gap_to_s = fields.number_at(*pair->get(1), "synthetic_gap_s", kGapS);
    if (*config.synthetic_gap_to_s <= *config.synthetic_gap_from_s) {
      fields.fail(node, "synthetic_gap_s", "the end must come after the start");
    }
  }
  fields.reject_unknown();
  return config;
}

}  // namespace

control::Result<CameraConfig, SourceError> parse_camera_config(std::string_view toml_text,
                                                               const std::string& file) {
  return util::as_result([&] {
    const toml::table root = util::parse_toml(toml_text, file);
    const TomlReader sections(file, "", root, util::kDaemonWording);
    const std::optional<TomlReader> camera = sections.section("camera");
    return camera ? read_camera(*camera) : CameraConfig{};
  });
}

control::Result<CameraConfig, SourceError> load_camera_config(const std::string& path) {
  auto text = util::read_input_file(path, util::kMaxSettingsFileBytes, "a settings file");
  if (!text) return text.error();
  return parse_camera_config(text.value(), path);
}

}  // namespace hatchlight::camera
