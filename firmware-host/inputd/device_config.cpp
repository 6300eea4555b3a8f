#include "inputd/device_config.h"

#include <algorithm>
#include <initializer_list>

#include <toml++/toml.h>

#include "mapping/toml_table_reader.h"

#include "hid/hid_usage_name.h"

namespace hatchlight::inputd {

namespace {

using mapping::SourceError;

using mapping::TomlTableReader;

// vid/pid: both or neither.
std::pair<std::optional<std::uint16_t>, std::optional<std::uint16_t>> ids(const TomlTableReader& reader) {
  const std::optional<std::int64_t> vid = reader.integer("vid", 0, 0xFFFF);
  const std::optional<std::int64_t> pid = reader.integer("pid", 0, 0xFFFF);
  if (vid.has_value() != pid.has_value()) reader.fail(nullptr, vid ? "pid" : "vid", "vid and pid go together");
  if (!vid) return {};
  return {static_cast<std::uint16_t>(*vid), static_cast<std::uint16_t>(*pid)};
}

GpioKnobDevice read_gpio(const TomlTableReader& reader, const std::string& name) {
  reader.only({"chip", "a", "b", "sw", "button", "steps_per_detent", "acceleration"});
  GpioKnobDevice device{.name = name};
  device.pins.chip = reader.text("chip").value_or("gpiochip0");
  constexpr std::int64_t kMaxLine = 1023;
  device.pins.a = static_cast<unsigned>(reader.required_integer("a", 0, kMaxLine));
  device.pins.b = static_cast<unsigned>(reader.required_integer("b", 0, kMaxLine));
  if (const std::optional<std::int64_t> sw = reader.integer("sw", 0, kMaxLine)) {
    device.pins.sw = static_cast<unsigned>(*sw);
    device.button_input = reader.text("button").value_or("");
    if (device.button_input.empty()) reader.fail(nullptr, "button", "missing: the input the switch `sw` drives");
  } else if (reader.table().get("button")) {
    reader.fail(reader.table().get("button"), "button", "needs `sw`, the switch's line");
  }
  if (device.pins.a == device.pins.b || (device.pins.sw && (*device.pins.sw == device.pins.a || *device.pins.sw == device.pins.b))) {
    reader.fail(nullptr, "", "a, b and sw must be different lines");
  }
  device.steps_per_detent = static_cast<int>(reader.integer("steps_per_detent", 1, 4).value_or(4));
  if (device.steps_per_detent == 3) reader.fail(reader.table().get("steps_per_detent"), "steps_per_detent", "must be 1, 2 or 4");
  device.acceleration = reader.boolean("acceleration").value_or(false);
  return device;
}

HidControllerDevice read_hid(const TomlTableReader& reader, const std::string& name) {
  reader.only({"vid", "pid", "usages"});
  HidControllerDevice device{.name = name};
  std::tie(device.vendor_id, device.product_id) = ids(reader);
  const toml::node* node = reader.table().get("usages");
  if (!node) reader.fail(nullptr, "usages", "missing: which usage drives which input, e.g. { dial = \"knob0\" }");
  const toml::table* usages = node->as_table();
  if (!usages || usages->empty()) reader.fail(node, "usages", "expected a table of usage = \"input\"");
  for (const auto& [usage_name, input] : *usages) {
    const std::string field = "usages." + std::string(usage_name.str());
    const std::optional<hid::ExtendedUsage> usage = hid::parse_usage_name(usage_name.str());
    if (!usage) {
      reader.fail(&input, field, "unknown usage (expected x, y, z, rx, ry, rz, slider, dial, wheel, "
                                 "button.N or 0xPAGE:0xID)");
    }
    const std::optional<std::string> target = input.value_exact<std::string>();
    if (!target || target->empty()) reader.fail(&input, field, "must name an input, e.g. \"knob0\"");
    device.usages.push_back({*usage, *target});
  }
  return device;
}

EvdevInputDevice read_evdev(const TomlTableReader& reader, const std::string& name) {
  reader.only({"name", "vid", "pid", "turn", "button", "grab"});
  EvdevInputDevice device{.name = name};
  device.device_name = reader.text("name").value_or("");
  std::tie(device.vendor_id, device.product_id) = ids(reader);
  if (device.device_name.empty() && !device.vendor_id) {
    reader.fail(nullptr, "name", "missing: the device's name (or vid and pid) to find it by");
  }
  device.turn_input = reader.text("turn").value_or("");
  device.button_input = reader.text("button").value_or("");
  if (device.turn_input.empty() && device.button_input.empty()) {
    reader.fail(nullptr, "turn", "missing: the input its turns drive (or `button`)");
  }
  device.grab = reader.boolean("grab").value_or(true);
  return device;
}

template <class Device, class Read>
void read_section(const toml::table& root, const std::string& file, std::string_view section,
                  std::vector<Device>& out, Read read) {
  const toml::node* node = root.get(section);
  if (!node) return;
  const toml::table* tables = node->as_table();
  if (!tables) {
    throw SourceError{file, static_cast<int>(node->source().begin.line), std::string(section),
                      "expected [" + std::string(section) + ".NAME] tables"};
  }
  for (const auto& [name, entry] : *tables) {
    const std::string prefix = std::string(section) + "." + std::string(name.str());
    const toml::table* table = entry.as_table();
    if (!table) throw SourceError{file, static_cast<int>(entry.source().begin.line), prefix, "expected a table"};
    Device device = read(TomlTableReader(file, prefix, *table), std::string(name.str()));
    device.line = static_cast<int>(table->source().begin.line);
    out.push_back(std::move(device));
  }
}

}  // namespace

control::Result<DeviceConfig, SourceError> parse_device_config(std::string_view toml_text, const std::string& file) {
  try {
    const toml::table root = toml::parse(toml_text, file);
    DeviceConfig config;
    read_section(root, file, "gpio", config.gpio, read_gpio);
    read_section(root, file, "hid", config.hid, read_hid);
    read_section(root, file, "evdev", config.evdev, read_evdev);
    return config;
  } catch (const toml::parse_error& error) {
    return SourceError{file, static_cast<int>(error.source().begin.line), "", std::string(error.description())};
  } catch (const SourceError& error) {
    return error;
  }
}

control::Result<DeviceConfig, SourceError> load_device_config(const std::string& path) {
  auto text = mapping::read_source_file(path);
  if (!text) return text.error();
  return parse_device_config(text.value(), path);
}

}  // namespace hatchlight::inputd
