#include "mapping/mapping.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "control/util/input_file.h"
#include "control/util/toml_reader.h"

namespace hatchlight::mapping {

namespace {

using control::KeySpec;
using control::ValueType;
using util::TomlReader;

double as_double(const control::Value& value) {
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return static_cast<double>(*integer);
  return std::get<double>(value);
}

// The value `raw` becomes under the binding's range rule, typed for its key.
control::Value step_value(const Binding& binding, double raw) {
  double value = raw;
  if (binding.wrap) {
    const double span = binding.hi - binding.lo;
    value = binding.lo + std::fmod(value - binding.lo, span);
    if (value < binding.lo) value += span;
    if (value >= binding.hi) value = binding.lo;  // fmod rounding at the seam
  } else {
    value = std::clamp(value, binding.lo, binding.hi);
  }
  if (binding.spec->type == ValueType::Int) return static_cast<std::int64_t>(std::llround(value));
  return value;
}

// The input this binding listens to: `input = "..."`, else the table's own name (so one
// button can have a short-press and a long-press binding under two table names).
std::string input_name(const TomlReader& fields, const std::string& table_name) {
  std::string name = table_name;
  fields.non_empty_text("input", name);
  return name;
}

InputEvent::Kind trigger(const TomlReader& fields) {
  const toml::node* node = fields.node("trigger");
  if (!node) return InputEvent::Kind::Press;
  const std::optional<std::string> name = node->value<std::string>();
  if (name == "press") return InputEvent::Kind::Press;
  if (name == "long_press") return InputEvent::Kind::LongPress;
  fields.fail(node, "trigger", "expected press or long_press");
}

std::pair<double, double> read_range(const TomlReader& fields, const toml::node& range,
                                     std::string_view field) {
  const toml::array* bounds = range.as_array();
  if (!bounds || bounds->size() != 2) fields.fail(&range, field, "expected [low, high]");
  const double lo = fields.number_at(*bounds->get(0), field, util::kAnyFiniteNumber);
  const double hi = fields.number_at(*bounds->get(1), field, util::kAnyFiniteNumber);
  if (!(lo < hi)) fields.fail(&range, field, "low must be below high");
  return {lo, hi};
}

// `range` within the key's own range; the key's range when absent.
void read_key_range(const TomlReader& fields, Binding& binding) {
  const KeySpec& spec = *binding.spec;
  binding.lo = spec.min;
  binding.hi = spec.max;
  const toml::node* range = fields.node("range");
  if (!range) return;
  std::tie(binding.lo, binding.hi) = read_range(fields, *range, "range");
  if (binding.lo < spec.min || binding.hi > spec.max) {
    fields.fail(range, "range",
                "outside " + std::string(spec.key) + "'s range " + control::describe_range(spec));
  }
}

const KeySpec& key_spec(const TomlReader& fields) {
  std::string name;
  if (!fields.text("key", name))
    fields.fail(nullptr, "key", "missing: which control key this input drives");
  const KeySpec* spec = control::find_key(name);
  if (!spec) fields.fail(fields.node("key"), "key", "unknown control key '" + name + "'");
  // The daemon is quiet while the display is off, so an input could never switch it on again,
  // and its full state at every reconnect would undo the schedule.
  if (spec->key == "power") {
    fields.fail(fields.node("key"), "key",
                "'power' is the renderer's own ([schedule], `hatchlight ctl set power=`)");
  }
  return *spec;
}

Binding::Action action(const TomlReader& fields) {
  const toml::node* node = fields.node("action");
  if (!node) fields.fail(nullptr, "action", "missing: step, cycle, toggle or absolute");
  const std::optional<std::string> name = node->value<std::string>();
  if (name == "step") return Binding::Action::Step;
  if (name == "cycle") return Binding::Action::Cycle;
  if (name == "toggle") return Binding::Action::Toggle;
  if (name == "absolute") return Binding::Action::Absolute;
  fields.fail(node, "action", "expected step, cycle, toggle or absolute");
}

void require_type(const TomlReader& fields, const KeySpec& spec,
                  std::initializer_list<ValueType> types, std::string_view action) {
  if (std::find(types.begin(), types.end(), spec.type) != types.end()) return;
  fields.fail(fields.node("key"), "key",
              std::string(action) + " cannot drive " + std::string(control::type_name(spec.type)) +
                  " key '" + std::string(spec.key) + "'");
}

// A field of another action: present, an error; absent, not one this action knows.
void forbid(const TomlReader& fields, std::string_view field, std::string_view action) {
  if (const toml::node* node = fields.table().get(field)) {
    fields.fail(node, field, "not used by action " + std::string(action));
  }
}

// `initial` (default: the key's default), checked against the binding's range.
control::Value numeric_initial(const TomlReader& fields, const Binding& binding) {
  const bool integral = binding.spec->type == ValueType::Int;
  double initial = as_double(binding.spec->default_value);
  if (const toml::node* given = fields.node("initial")) {
    initial = fields.number_at(*given, "initial", util::kAnyFiniteNumber);
    const bool inside =
        initial >= binding.lo && (binding.wrap ? initial < binding.hi : initial <= binding.hi);
    if (!inside) fields.fail(given, "initial", "outside the range of this input");
    if (integral && initial != std::round(initial))
      fields.fail(given, "initial", "must be a whole number");
  }
  return step_value(binding, initial);
}

control::Value read_step(const TomlReader& fields, Binding& binding) {
  const KeySpec& spec = *binding.spec;
  require_type(fields, spec, {ValueType::Float, ValueType::Int}, "step");
  forbid(fields, "values", "step");
  forbid(fields, "input_range", "step");
  const toml::node* step = fields.node("step");
  if (!step) fields.fail(nullptr, "step", "missing: change per detent");
  binding.step = fields.number_at(*step, "step", util::kAnyFiniteNumber);
  if (binding.step == 0.0) fields.fail(step, "step", "must not be zero");
  const bool integral = spec.type == ValueType::Int;
  if (integral && binding.step != std::round(binding.step)) {
    fields.fail(step, "step", "must be a whole number for int key " + std::string(spec.key));
  }

  binding.wrap = spec.wraps;
  if (const toml::node* mode = fields.node("mode")) {
    const std::optional<std::string> name = mode->value<std::string>();
    if (name != "wrap" && name != "clamp") fields.fail(mode, "mode", "expected wrap or clamp");
    binding.wrap = *name == "wrap";
    if (binding.wrap && integral) fields.fail(mode, "mode", "wrap needs a float key");
  }

  read_key_range(fields, binding);

  if (!binding.wrap && spec.max_exclusive && binding.hi >= spec.max) {
    fields.fail(fields.node("range"), "range",
                "clamping needs a high end below " + control::format_value(spec.max) +
                    " (or mode = \"wrap\")");
  }

  return numeric_initial(fields, binding);
}

control::Value read_absolute(const TomlReader& fields, Binding& binding) {
  const KeySpec& spec = *binding.spec;
  require_type(fields, spec, {ValueType::Float, ValueType::Int}, "absolute");
  for (std::string_view field : {"step", "mode", "values"}) forbid(fields, field, "absolute");
  read_key_range(fields, binding);
  if (spec.max_exclusive && binding.hi >= spec.max) {
    fields.fail(fields.node("range"), "range",
                "needs a high end below " + control::format_value(spec.max));
  }
  if (const toml::node* range = fields.node("input_range")) {
    std::tie(binding.input_lo, binding.input_hi) = read_range(fields, *range, "input_range");
    binding.has_input_range = true;
  }
  return numeric_initial(fields, binding);
}

control::Value read_cycle(const TomlReader& fields, Binding& binding) {
  const KeySpec& spec = *binding.spec;
  require_type(fields, spec, {ValueType::Enum}, "cycle");
  for (std::string_view field : {"step", "mode", "range", "input_range"})
    forbid(fields, field, "cycle");
  if (const toml::node* values = fields.node("values")) {
    const toml::array* names = values->as_array();
    if (!names || names->empty())
      fields.fail(values, "values", "expected a non-empty list of names");
    for (const toml::node& entry : *names) {
      // An open key's names (the styles) are the renderer's to check: it refuses one it lacks.
      const std::optional<std::string> name = entry.value<std::string>();
      if (!name || control::check_value(spec, control::Value(*name))) {
        fields.fail(&entry, "values", "expected one of " + control::describe_range(spec));
      }
      if (std::find(binding.cycle.begin(), binding.cycle.end(), *name) != binding.cycle.end()) {
        fields.fail(&entry, "values", "'" + *name + "' listed twice");
      }
      binding.cycle.push_back(*name);
    }
  } else {
    binding.cycle.assign(spec.choices.begin(), spec.choices.end());
  }
  std::string initial = std::get<std::string>(spec.default_value);
  if (std::find(binding.cycle.begin(), binding.cycle.end(), initial) == binding.cycle.end()) {
    initial = binding.cycle.front();
  }
  if (const toml::node* given = fields.node("initial")) {
    const std::optional<std::string> name = given->value<std::string>();
    if (!name ||
        std::find(binding.cycle.begin(), binding.cycle.end(), *name) == binding.cycle.end()) {
      fields.fail(given, "initial", "must be one of the cycled values");
    }
    initial = *name;
  }
  return initial;
}

control::Value read_toggle(const TomlReader& fields, Binding& binding) {
  require_type(fields, *binding.spec, {ValueType::Bool}, "toggle");
  for (std::string_view field : {"step", "mode", "range", "values", "input_range"}) {
    forbid(fields, field, "toggle");
  }
  bool initial = std::get<bool>(binding.spec->default_value);
  fields.boolean("initial", initial);
  return initial;
}

// Reads one [input.NAME] table: the binding and its starting value.
std::pair<Binding, control::Value> read_binding(const TomlReader& fields, const std::string& name) {
  Binding binding;
  binding.input = input_name(fields, name);
  binding.spec = &key_spec(fields);
  binding.action = action(fields);
  if (binding.action != Binding::Action::Cycle && binding.action != Binding::Action::Toggle) {
    forbid(fields, "trigger", "step or absolute");
  } else {
    binding.trigger = trigger(fields);
  }
  control::Value initial;
  switch (binding.action) {
    case Binding::Action::Step:
      initial = read_step(fields, binding);
      break;
    case Binding::Action::Cycle:
      initial = read_cycle(fields, binding);
      break;
    case Binding::Action::Toggle:
      initial = read_toggle(fields, binding);
      break;
    case Binding::Action::Absolute:
      initial = read_absolute(fields, binding);
      break;
  }
  fields.reject_unknown();
  return {std::move(binding), std::move(initial)};
}

// What `binding` makes of `event` given the key's current value; nullopt when it does not react.
std::optional<control::Value> next_value(const Binding& binding, const InputEvent& event,
                                         const control::Value& current) {
  using Kind = InputEvent::Kind;
  switch (binding.action) {
    case Binding::Action::Step:
      if (event.kind != Kind::Turn) return std::nullopt;
      return step_value(binding,
                        as_double(current) + binding.step * static_cast<double>(event.detents));
    case Binding::Action::Cycle: {
      if (event.kind != binding.trigger) return std::nullopt;
      const auto& cycle = binding.cycle;
      auto at = std::find(cycle.begin(), cycle.end(), std::get<std::string>(current));
      // A value outside the cycle (set by another binding) restarts it at the first entry.
      return (at == cycle.end() || at + 1 == cycle.end()) ? cycle.front() : *(at + 1);
    }
    case Binding::Action::Toggle:
      if (event.kind != binding.trigger) return std::nullopt;
      return !std::get<bool>(current);
    case Binding::Action::Absolute: {
      if (event.kind != Kind::Position) return std::nullopt;
      const double in_lo =
          binding.has_input_range ? binding.input_lo : static_cast<double>(event.position_min);
      const double in_hi =
          binding.has_input_range ? binding.input_hi : static_cast<double>(event.position_max);
      if (!(in_lo < in_hi)) return std::nullopt;  // no range known: nothing sensible to map
      const double fraction =
          std::clamp((static_cast<double>(event.position) - in_lo) / (in_hi - in_lo), 0.0, 1.0);
      return step_value(binding, binding.lo + fraction * (binding.hi - binding.lo));
    }
  }
  return std::nullopt;
}

// Vocabulary order, so the full state reads the same whatever order the file uses.
void sort_by_vocabulary(control::Update& values) {
  const auto rank = [](const control::Assignment& a) { return control::find_key(a.key); };
  std::sort(values.begin(), values.end(),
            [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
}

}  // namespace

control::Result<Mapping, SourceError> Mapping::parse(std::string_view toml_text,
                                                     const std::string& file) {
  return util::as_result([&] {
    const toml::table root = util::parse_toml(toml_text, file);
    const TomlReader sections(file, "", root, util::kDaemonWording);
    for (const auto& [name, node] : root) {
      const bool device = std::find(std::begin(kDeviceSections), std::end(kDeviceSections),
                                    name.str()) != std::end(kDeviceSections);
      // [mqtt] is the room publisher's (control/room/mqtt_settings.h), read by the run command.
      if (name.str() != "input" && name.str() != "mqtt" && !device) {
        sections.fail(&node, name.str(),
                      "unknown section (expected [input.NAME], [gpio.NAME], [hid.NAME] or "
                      "[evdev.NAME] tables, [camera], [osc] or [mqtt])");
      }
    }
    Mapping mapping;
    const std::optional<TomlReader> inputs = sections.section("input");
    if (!inputs) return mapping;
    for (const auto& [name, node] : inputs->table()) {
      const std::string input(name.str());
      auto [binding, initial] = read_binding(*inputs->section(input), input);
      const std::string key(binding.spec->key);
      auto same_key = [&](const control::Assignment& a) { return a.key == key; };
      if (std::none_of(mapping.values_.begin(), mapping.values_.end(), same_key)) {
        mapping.values_.push_back({key, std::move(initial)});
      }
      mapping.bindings_.push_back(std::move(binding));
    }
    sort_by_vocabulary(mapping.values_);
    return mapping;
  });
}

control::Result<Mapping, SourceError> Mapping::load(const std::string& path) {
  auto text = util::read_input_file(path, util::kMaxSettingsFileBytes, "a settings file");
  if (!text) return text.error();
  return parse(text.value(), path);
}

bool Mapping::maps(std::string_view input) const {
  return std::any_of(bindings_.begin(), bindings_.end(),
                     [&](const Binding& b) { return b.input == input; });
}

control::Update Mapping::full_state() const { return values_; }

void Mapping::carry_over(const control::Update& previous) {
  for (control::Assignment& current : values_) {
    auto old = std::find_if(previous.begin(), previous.end(),
                            [&](const control::Assignment& a) { return a.key == current.key; });
    if (old == previous.end() || old->value.index() != current.value.index()) continue;
    control::Value carried = old->value;
    for (const Binding& binding : bindings_) {
      if (binding.spec->key != current.key) continue;
      if (binding.action == Binding::Action::Step || binding.action == Binding::Action::Absolute) {
        carried = step_value(binding, as_double(carried));  // held to this binding's range
      } else if (binding.action == Binding::Action::Cycle &&
                 std::find(binding.cycle.begin(), binding.cycle.end(),
                           std::get<std::string>(carried)) == binding.cycle.end()) {
        carried = current.value;  // a choice this cycle no longer offers
      }
    }
    current.value = std::move(carried);
  }
}

control::Update Mapping::assign(const control::Update& update) {
  control::Update changed;
  for (const control::Assignment& assignment : update) {
    auto current = std::find_if(values_.begin(), values_.end(), [&](const control::Assignment& a) {
      return a.key == assignment.key;
    });
    if (current == values_.end()) {
      values_.push_back(assignment);
      sort_by_vocabulary(values_);
    } else if (current->value == assignment.value) {
      continue;
    } else {
      current->value = assignment.value;
    }
    changed.push_back(assignment);
  }
  return changed;
}

control::Update Mapping::apply(const InputEvent& event) {
  control::Update changed;
  for (const Binding& binding : bindings_) {
    if (binding.input != event.input) continue;
    auto current = std::find_if(values_.begin(), values_.end(), [&](const control::Assignment& a) {
      return a.key == binding.spec->key;
    });
    std::optional<control::Value> next = next_value(binding, event, current->value);
    if (!next || *next == current->value) continue;
    current->value = std::move(*next);
    auto same = std::find_if(changed.begin(), changed.end(),
                             [&](const control::Assignment& a) { return a.key == current->key; });
    if (same == changed.end()) {
      changed.push_back(*current);
    } else {
      same->value = current->value;
    }
  }
  return changed;
}

}  // namespace hatchlight::mapping
