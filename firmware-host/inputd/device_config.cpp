#include "inputd/device_config.h"

#include "control/util/input_file.h"
#include "control/util/toml_reader.h"
#include "hid/hid_usage_name.h"

namespace hatchlight::inputd {

namespace {

using mapping::SourceError;
using util::Range;
using util::TomlReader;

constexpr Range<unsigned> kGpioLine{0, 1023};
constexpr Range<std::uint16_t> kUsbId{0, 0xFFFF};

// vid/pid: both or neither.
std::pair<std::optional<std::uint16_t>, std::optional<std::uint16_t>> ids(
    const TomlReader& fields) {
  std::uint16_t vid = 0, pid = 0;
  const bool has_vid = fields.integer("vid", kUsbId, vid);
  const bool has_pid = fields.integer("pid", kUsbId, pid);
  if (has_vid != has_pid) {
    const std::string_view given = has_vid ? "vid" : "pid";
    fields.fail(
        fields.node(given), given,
        std::string("needs ") + (has_vid ? "pid" : "vid") + " too: vid and pid go together");
  }
  if (!has_vid) return {};
  return {vid, pid};
}

// A GPIO line number that must be there.
unsigned required_line(const TomlReader& fields, std::string_view field) {
  unsigned line = 0;
  if (!fields.integer(field, kGpioLine, line)) fields.fail(nullptr, field, "missing");
  return line;
}

GpioKnobDevice read_gpio(const TomlReader& fields, const std::string& name) {
  GpioKnobDevice device{.name = name};
  fields.non_empty_text("chip", device.pins.chip);
  device.pins.a = required_line(fields, "a");
  device.pins.b = required_line(fields, "b");
  if (unsigned sw = 0; fields.integer("sw", kGpioLine, sw)) {
    device.pins.sw = sw;
    if (!fields.non_empty_text("button", device.button_input)) {
      fields.fail(nullptr, "button", "missing: the input the switch `sw` drives");
    }
  } else if (const toml::node* button = fields.node("button")) {
    fields.fail(button, "button", "needs `sw`, the switch's line");
  }
  // At the line of the field that repeats an earlier one.
  if (device.pins.a == device.pins.b) {
    fields.fail(fields.node("b"), "b", "a, b and sw must be different lines");
  }
  if (device.pins.sw && (*device.pins.sw == device.pins.a || *device.pins.sw == device.pins.b)) {
    fields.fail(fields.node("sw"), "sw", "a, b and sw must be different lines");
  }
  if (fields.integer("steps_per_detent", Range<int>{1, 4}, device.steps_per_detent) &&
      device.steps_per_detent == 3) {
    fields.fail(fields.node("steps_per_detent"), "steps_per_detent", "must be 1, 2 or 4");
  }
  fields.boolean("acceleration", device.acceleration);
  return device;
}

HidControllerDevice read_hid(const TomlReader& fields, const std::string& name) {
  HidControllerDevice device{.name = name};
  std::tie(device.vendor_id, device.product_id) = ids(fields);
  const toml::node* node = fields.node("usages");
  if (!node)
    fields.fail(nullptr, "usages",
                "missing: which usage drives which input, e.g. { dial = \"knob0\" }");
  const toml::table* usages = node->as_table();
  if (!usages || usages->empty())
    fields.fail(node, "usages", "expected a table of usage = \"input\"");
  for (const auto& [usage_name, input] : *usages) {
    const std::string field = "usages." + std::string(usage_name.str());
    const std::optional<hid::ExtendedUsage> usage = hid::parse_usage_name(usage_name.str());
    if (!usage) {
      fields.fail(&input, field,
                  "unknown usage (expected x, y, z, rx, ry, rz, slider, dial, wheel, "
                  "button.N or 0xPAGE:0xID)");
    }
    const std::optional<std::string> target = input.value_exact<std::string>();
    if (!target || target->empty())
      fields.fail(&input, field, "must name an input, e.g. \"knob0\"");
    device.usages.push_back({*usage, *target});
  }
  return device;
}

EvdevInputDevice read_evdev(const TomlReader& fields, const std::string& name) {
  EvdevInputDevice device{.name = name};
  fields.non_empty_text("name", device.device_name);
  std::tie(device.vendor_id, device.product_id) = ids(fields);
  if (device.device_name.empty() && !device.vendor_id) {
    fields.fail(nullptr, "name", "missing: the device's name (or vid and pid) to find it by");
  }
  fields.non_empty_text("turn", device.turn_input);
  fields.non_empty_text("button", device.button_input);
  if (device.turn_input.empty() && device.button_input.empty()) {
    fields.fail(nullptr, "turn", "missing: the input its turns drive (or `button`)");
  }
  fields.boolean("grab", device.grab);
  return device;
}

// Every [SECTION.NAME] table, read by `read`.
template <class Device, class Read>
void read_section(const TomlReader& root, std::string_view section, std::vector<Device>& out,
                  Read read) {
  const toml::node* node = root.node(section);
  if (!node) return;
  if (!node->is_table())
    root.fail(node, section, "expected [" + std::string(section) + ".NAME] tables");
  const TomlReader tables = *root.section(section);
  for (const auto& [name, entry] : tables.table()) {
    const TomlReader fields = *tables.section(name.str());
    Device device = read(fields, std::string(name.str()));
    fields.reject_unknown();
    device.line = static_cast<int>(fields.table().source().begin.line);
    out.push_back(std::move(device));
  }
}

}  // namespace

control::Result<DeviceConfig, SourceError> parse_device_config(std::string_view toml_text,
                                                               const std::string& file) {
  return util::as_result([&] {
    const toml::table root = util::parse_toml(toml_text, file);
    const TomlReader sections(file, "", root, util::kDaemonWording);
    DeviceConfig config;
    read_section(sections, "gpio", config.gpio, read_gpio);
    read_section(sections, "hid", config.hid, read_hid);
    read_section(sections, "evdev", config.evdev, read_evdev);
    config.osc = osc::read_osc_section(sections);
    return config;
  });
}

control::Result<DeviceConfig, SourceError> load_device_config(const std::string& path) {
  auto text = util::read_input_file(path, util::kMaxSettingsFileBytes, "a settings file");
  if (!text) return text.error();
  return parse_device_config(text.value(), path);
}

}  // namespace hatchlight::inputd
