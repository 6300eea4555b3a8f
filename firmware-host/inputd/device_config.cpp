#include "inputd/device_config.h"

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <toml++/toml.h>

#include "hid/hid_usage_name.h"

namespace hatchlight::inputd {

namespace {

using mapping::SourceError;

// Reads the fields of one [SECTION.NAME] table; every error names file, line and dotted key.
class DeviceTableReader {
 public:
  DeviceTableReader(const std::string& file, std::string prefix, const toml::table& table)
      : file_(file), prefix_(std::move(prefix)), table_(table) {}

  [[noreturn]] void fail(const toml::node* at, std::string_view field, std::string message) const {
    const toml::source_region& where = at ? at->source() : table_.source();
    throw SourceError{file_, static_cast<int>(where.begin.line),
                      prefix_ + (field.empty() ? "" : "." + std::string(field)), std::move(message)};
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

  std::optional<std::int64_t> integer(std::string_view field, std::int64_t lo, std::int64_t hi) const {
    const toml::node* node = table_.get(field);
    if (!node) return std::nullopt;
    const std::optional<std::int64_t> value = node->value_exact<std::int64_t>();
    if (!value || *value < lo || *value > hi) {
      fail(node, field, "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    return value;
  }

  std::int64_t required_integer(std::string_view field, std::int64_t lo, std::int64_t hi) const {
    const std::optional<std::int64_t> value = integer(field, lo, hi);
    if (!value) fail(nullptr, field, "missing");
    return *value;
  }

  std::optional<bool> boolean(std::string_view field) const {
    const toml::node* node = table_.get(field);
    if (!node) return std::nullopt;
    const toml::value<bool>* value = node->as_boolean();  // not value<bool>: no int conversion
    if (!value) fail(node, field, "must be true or false");
    return value->get();
  }

  // vid/pid: both or neither.
  std::pair<std::optional<std::uint16_t>, std::optional<std::uint16_t>> ids() const {
    const std::optional<std::int64_t> vid = integer("vid", 0, 0xFFFF);
    const std::optional<std::int64_t> pid = integer("pid", 0, 0xFFFF);
    if (vid.has_value() != pid.has_value()) fail(nullptr, vid ? "pid" : "vid", "vid and pid go together");
    if (!vid) return {};
    return {static_cast<std::uint16_t>(*vid), static_cast<std::uint16_t>(*pid)};
  }

  const toml::table& table() const { return table_; }

 private:
  const std::string& file_;
  std::string prefix_;
  const toml::table& table_;
};

GpioKnobDevice read_gpio(const DeviceTableReader& reader, const std::string& name) {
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

HidControllerDevice read_hid(const DeviceTableReader& reader, const std::string& name) {
  reader.only({"vid", "pid", "usages"});
  HidControllerDevice device{.name = name};
  std::tie(device.vendor_id, device.product_id) = reader.ids();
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

EvdevInputDevice read_evdev(const DeviceTableReader& reader, const std::string& name) {
  reader.only({"name", "vid", "pid", "turn", "button", "grab"});
  EvdevInputDevice device{.name = name};
  device.device_name = reader.text("name").value_or("");
  std::tie(device.vendor_id, device.product_id) = reader.ids();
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
    Device device = read(DeviceTableReader(file, prefix, *table), std::string(name.str()));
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
  std::ifstream in(path, std::ios::binary);
  if (!in) return SourceError{path, 0, "", "cannot open"};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_device_config(text.str(), path);
}

}  // namespace hatchlight::inputd
