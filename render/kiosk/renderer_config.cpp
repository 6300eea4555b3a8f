#include "kiosk/renderer_config.h"

#include <algorithm>
#include <array>
#include <tuple>

#include <spdlog/fmt/fmt.h>

#include "control/scene_reference.h"
#include "control/util/toml_reader.h"
#include "platform/display_choice.h"
#include "scene/scene.h"

namespace hatchlight::app {
namespace {

using util::Range;
using util::TomlReader;

constexpr Range<int> kDisplaySidePx{16, 8192};
// display.rotation: whole turns of 90 degrees within one revolution (then checked to be one).
constexpr Range<int> kRotationDeg{0, 270};
// [control] idle_timeout_s: above the input daemon's 10 s heartbeat with room to spare, and at
// most an hour, past which a silent connection holding a slot is a lockout.
constexpr Range<int> kIdleTimeoutS{15, 3600};
// [attract] dwell_minutes: a scene change is a load (seconds for a heavy scene), so at least a
// minute between two; at most a day, past which the rotation would never be seen.
constexpr Range<double> kDwellMinutes{1.0, 24.0 * 60.0};
// [attract] scenes: more would not be seen in a day at the shortest dwell anyway.
constexpr std::size_t kMaxAttractScenes = 64;

// [schedule]: a day with more spans than this, or more closure dates, is refused at that line.
// Twelve openings a day and about three years of closures are more than any exhibit lists; the
// caps keep a runaway list from making each look at the schedule slow.
constexpr std::size_t kMaxSpansPerDay = 12;
constexpr std::size_t kMaxClosedDates = 1000;

constexpr std::array<const char*, 7> kWeekdayFields{"monday", "tuesday",  "wednesday", "thursday",
                                                    "friday", "saturday", "sunday"};

// A list field's array (a single value is refused: a day's hours are always a list).
const toml::array& list_field(const TomlReader& fields, const toml::node& node,
                              std::string_view field, std::size_t max_items,
                              const std::string& example) {
  const toml::array* items = node.as_array();
  if (items == nullptr) fields.fail(&node, field, "expected a list, e.g. " + example);
  if (items->size() > max_items) {
    fields.fail(&node, field, fmt::format("more than {} entries", max_items));
  }
  return *items;
}

std::vector<OpeningSpan> read_day(const TomlReader& fields, std::string_view field) {
  std::vector<OpeningSpan> spans;
  const toml::node* node = fields.node(field);
  for (const toml::node& entry :
       list_field(fields, *node, field, kMaxSpansPerDay, "[\"10:00-18:00\"], or [] for closed")) {
    const std::optional<std::string> text = entry.value_exact<std::string>();
    const std::optional<OpeningSpan> span = text ? parse_opening_span(*text) : std::nullopt;
    if (!span) {
      fields.fail(&entry, field,
                  (text ? "'" + *text + "': " : std::string()) +
                      "expected \"HH:MM-HH:MM\" from 00:00 to 24:00, open and close different "
                      "(a close before the open is the next day)");
    }
    spans.push_back(*span);
  }
  return spans;
}

std::vector<std::chrono::year_month_day> read_closures(const TomlReader& fields) {
  std::vector<std::chrono::year_month_day> dates;
  const toml::node* node = fields.node("closed");
  if (node == nullptr) return dates;
  for (const toml::node& entry :
       list_field(fields, *node, "closed", kMaxClosedDates, "[\"2026-12-25\"]")) {
    std::optional<std::chrono::year_month_day> date;
    std::string shown;
    if (const toml::value<toml::date>* toml_date = entry.as_date()) {
      const toml::date& d = toml_date->get();
      date = std::chrono::year_month_day{std::chrono::year{d.year}, std::chrono::month{d.month},
                                         std::chrono::day{d.day}};
    } else if (const std::optional<std::string> text = entry.value_exact<std::string>()) {
      date = parse_local_date(*text);
      shown = "'" + *text + "': ";
    }
    if (!date) fields.fail(&entry, "closed", shown + "expected a date YYYY-MM-DD");
    dates.push_back(*date);
  }
  return dates;
}

// [schedule]: weekdays (Monday to Friday) and weekend set several days at once; a day named on
// its own wins over them.
OpeningHours read_schedule(const TomlReader& fields) {
  OpeningHours hours;
  for (const auto& [field, first, last] :
       {std::tuple{"weekdays", 0, 4}, std::tuple{"weekend", 5, 6}}) {
    if (fields.node(field) == nullptr) continue;
    const std::vector<OpeningSpan> spans = read_day(fields, field);
    for (int day = first; day <= last; ++day) hours.week[day] = spans;
  }
  for (std::size_t day = 0; day < kWeekdayFields.size(); ++day) {
    if (fields.node(kWeekdayFields[day]) != nullptr) {
      hours.week[day] = read_day(fields, kWeekdayFields[day]);
    }
  }
  hours.closed = read_closures(fields);
  fields.reject_unknown();
  if (std::all_of(hours.week.begin(), hours.week.end(), [](const auto& d) { return d.empty(); })) {
    fields.fail(nullptr, "",
                "no opening hours on any day; without [schedule] the exhibit is always open");
  }
  return hours;
}

// [attract] scenes = ["a", "b"]: names (each must be found now) or paths.
std::vector<std::string> read_attract_scenes(const TomlReader& attract) {
  std::vector<std::string> scenes;
  const toml::node* node = attract.node("scenes");
  if (node == nullptr) return scenes;
  const toml::array* array = node->as_array();
  if (array == nullptr) attract.fail(node, "scenes", "expected an array of scene names");
  if (array->size() > kMaxAttractScenes) {
    attract.fail(node, "scenes",
                 fmt::format("{} scenes; at most {}", array->size(), kMaxAttractScenes));
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& item = *array->get(i);
    const std::string field = fmt::format("scenes[{}]", i);
    const std::optional<std::string_view> name = item.value<std::string_view>();
    if (!name) attract.fail(&item, field, "expected a scene name or path");
    if (std::optional<control::Error> error = control::check_scene_reference(*name)) {
      attract.fail(&item, field, error->message);
    }
    try {
      (void)scene::resolve_scene_path(std::string(*name));
    } catch (const std::exception& error) {
      attract.fail(&item, field, error.what());
    }
    scenes.emplace_back(*name);
  }
  return scenes;
}

RendererConfig read_config(const TomlReader& root, const std::string& path) {
  RendererConfig config;
  if (const std::optional<TomlReader> display = root.section("display")) {
    display->text("platform", config.platform);
    display->integer("width_px", kDisplaySidePx, config.width_px);
    display->integer("height_px", kDisplaySidePx, config.height_px);
    display->non_empty_text("connector", config.connector);
    if (display->text("mode", config.mode) && !platform::parse_mode_request(config.mode)) {
      display->fail(display->node("mode"), "mode",
                    fmt::format("expected {}, got '{}'", platform::kModeSyntax, config.mode));
    }
    if (display->integer("rotation", kRotationDeg, config.transform.rotation_deg) &&
        !platform::is_rotation(config.transform.rotation_deg)) {
      display->fail(display->node("rotation"), "rotation",
                    fmt::format("expected {}", platform::kRotationChoices));
    }
    if (std::string mirror; display->text("mirror", mirror)) {
      const std::optional<platform::Mirror> parsed = platform::parse_mirror(mirror);
      if (!parsed) {
        display->fail(display->node("mirror"), "mirror",
                      fmt::format("expected {}, got '{}'", platform::kMirrorChoices, mirror));
      }
      config.transform.mirror = *parsed;
    }
    display->reject_unknown();
    if (config.platform != "auto" && config.platform != "kms" && config.platform != "surfaceless" &&
        config.platform != "device") {
      display->fail(display->node("platform"), "platform",
                    "expected auto, kms, surfaceless or device");
    }
  }
  if (const std::optional<TomlReader> exhibit = root.section("exhibit")) {
    exhibit->text("scene", config.scene);
    exhibit->reject_unknown();
  }
  if (const std::optional<TomlReader> control = root.section("control")) {
    control->text("socket", config.socket_path);
    control->text("group", config.group);
    control->integer("idle_timeout_s", kIdleTimeoutS, config.idle_timeout_s);
    control->reject_unknown();
  }
  if (const std::optional<TomlReader> attract = root.section("attract")) {
    attract->number("idle_minutes", Range<double>{0.0, 24.0 * 60.0}, config.attract.idle_minutes);
    attract->number("azimuth_deg_per_s", Range<double>{-90.0, 90.0},
                    config.attract.azimuth_deg_per_s);
    config.attract.scenes = read_attract_scenes(*attract);
    attract->number("dwell_minutes", kDwellMinutes, config.attract.dwell_minutes);
    attract->reject_unknown();
  }
  if (const std::optional<TomlReader> auto_technique = root.section("auto")) {
    auto_technique->text("cache_dir", config.auto_technique.cache_dir);
    auto_technique->number("frame_budget_ms", Range<double>{1.0, 10000.0},
                           config.auto_technique.frame_budget_ms);
    auto_technique->reject_unknown();
  }
  if (const std::optional<TomlReader> schedule = root.section("schedule")) {
    config.schedule = read_schedule(*schedule);
  }
  root.node("mqtt");  // read_mqtt_section() checks its own fields
  root.reject_unknown();
  auto mqtt = control::room::read_mqtt_section(root.table(), path, control::room::MqttRole::Kiosk);
  if (!mqtt) throw mqtt.error();
  config.mqtt = std::move(mqtt).value();
  return config;
}

}  // namespace

RendererConfig load_renderer_config(const std::string& path) {
  return util::rethrow_as<ConfigError>([&] {
    const toml::table root = util::parse_settings_file(path);
    return read_config(TomlReader(path, "", root, util::kSettingsWording), path);
  });
}

std::vector<ConfigChange> config_changes(const RendererConfig& before,
                                         const RendererConfig& after) {
  std::vector<ConfigChange> changes;
  auto compare = [&changes](const char* field, const auto& old_value, const auto& new_value,
                            bool live) {
    if (old_value != new_value) {
      changes.push_back({field, fmt::format("{}", old_value), fmt::format("{}", new_value), live});
    }
  };
  compare("display.platform", before.platform, after.platform, false);
  compare("display.width_px", before.width_px, after.width_px, false);
  compare("display.height_px", before.height_px, after.height_px, false);
  compare("display.connector", before.connector, after.connector, false);
  compare("display.mode", before.mode, after.mode, false);
  compare("display.rotation", before.transform.rotation_deg, after.transform.rotation_deg, false);
  compare("display.mirror", platform::mirror_name(before.transform.mirror),
          platform::mirror_name(after.transform.mirror), false);
  compare("exhibit.scene", before.scene, after.scene, true);
  compare("control.socket", before.socket_path, after.socket_path, false);
  compare("control.group", before.group, after.group, false);
  compare("control.idle_timeout_s", before.idle_timeout_s, after.idle_timeout_s, true);
  compare("attract.idle_minutes", before.attract.idle_minutes, after.attract.idle_minutes, true);
  compare("attract.azimuth_deg_per_s", before.attract.azimuth_deg_per_s,
          after.attract.azimuth_deg_per_s, true);
  compare("attract.scenes", fmt::format("[{}]", fmt::join(before.attract.scenes, ", ")),
          fmt::format("[{}]", fmt::join(after.attract.scenes, ", ")), true);
  compare("attract.dwell_minutes", before.attract.dwell_minutes, after.attract.dwell_minutes, true);
  compare("auto.cache_dir", before.auto_technique.cache_dir, after.auto_technique.cache_dir, true);
  compare("auto.frame_budget_ms", before.auto_technique.frame_budget_ms,
          after.auto_technique.frame_budget_ms, true);
  if (before.schedule != after.schedule) {
    changes.push_back({"schedule", before.schedule ? "(before)" : "(none)",
                       after.schedule ? "(changed)" : "(none)", true});
  }
  if (!before.mqtt.same_connection(after.mqtt))
    changes.push_back({"mqtt", "(before)", "(changed)", false});
  return changes;
}

}  // namespace hatchlight::app
