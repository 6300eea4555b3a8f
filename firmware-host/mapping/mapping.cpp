#include "mapping/mapping.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include <toml++/toml.h>

namespace hatchlight::mapping {

namespace {

using control::KeySpec;
using control::ValueType;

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

// Reads one [input.NAME] table; every error names the file, line and dotted field.
class BindingReader {
 public:
  BindingReader(const std::string& file, const std::string& input, const toml::table& table)
      : file_(file), input_(input), table_(table) {}

  // The binding and its starting value.
  control::Result<std::pair<Binding, control::Value>, SourceError> read() {
    try {
      check_known_fields();
      Binding binding;
      binding.input = input_name();
      binding.spec = &key_spec();
      binding.action = action();
      if (binding.action != Binding::Action::Cycle && binding.action != Binding::Action::Toggle) {
        forbid("trigger", "step or absolute");
      } else {
        binding.trigger = trigger();
      }
      control::Value initial;
      switch (binding.action) {
        case Binding::Action::Step: initial = read_step(binding); break;
        case Binding::Action::Cycle: initial = read_cycle(binding); break;
        case Binding::Action::Toggle: initial = read_toggle(binding); break;
        case Binding::Action::Absolute: initial = read_absolute(binding); break;
      }
      return std::pair{std::move(binding), std::move(initial)};
    } catch (const SourceError& error) {
      return error;
    }
  }

 private:
  [[noreturn]] void fail(const toml::node* at, std::string_view field, std::string message) const {
    const toml::source_region& where = at ? at->source() : table_.source();
    throw SourceError{file_, static_cast<int>(where.begin.line),
                      "input." + input_ + (field.empty() ? "" : "." + std::string(field)),
                      std::move(message)};
  }

  void check_known_fields() const {
    static const std::vector<std::string_view> known = {
        "input", "key", "action", "step", "mode", "range", "values", "initial", "trigger", "input_range"};
    for (const auto& [name, node] : table_) {
      if (std::find(known.begin(), known.end(), name.str()) == known.end()) {
        fail(&node, name.str(),
             "unknown field (expected input, key, action, step, mode, range, values, initial, "
             "trigger, input_range)");
      }
    }
  }

  // The input this binding listens to: `input = "..."`, else the table's own name (so one
  // button can have a short-press and a long-press binding under two table names).
  std::string input_name() const {
    const toml::node* node = table_.get("input");
    if (!node) return input_;
    const std::optional<std::string> name = node->value<std::string>();
    if (!name || name->empty()) fail(node, "input", "must be a non-empty string");
    return *name;
  }

  InputEvent::Kind trigger() const {
    const toml::node* node = table_.get("trigger");
    if (!node) return InputEvent::Kind::Press;
    const std::optional<std::string> name = node->value<std::string>();
    if (name == "press") return InputEvent::Kind::Press;
    if (name == "long_press") return InputEvent::Kind::LongPress;
    fail(node, "trigger", "expected press or long_press");
  }

  std::pair<double, double> read_range(const toml::node& range, std::string_view field) const {
    const toml::array* bounds = range.as_array();
    if (!bounds || bounds->size() != 2) fail(&range, field, "expected [low, high]");
    const double lo = number(*bounds->get(0), field);
    const double hi = number(*bounds->get(1), field);
    if (!(lo < hi)) fail(&range, field, "low must be below high");
    return {lo, hi};
  }

  // `range` within the key's own range; the key's range when absent.
  void read_key_range(Binding& binding) const {
    const KeySpec& spec = *binding.spec;
    binding.lo = spec.min;
    binding.hi = spec.max;
    const toml::node* range = table_.get("range");
    if (!range) return;
    std::tie(binding.lo, binding.hi) = read_range(*range, "range");
    if (binding.lo < spec.min || binding.hi > spec.max) {
      fail(range, "range", "outside " + std::string(spec.key) + "'s range " +
                               control::describe_range(spec));
    }
  }

  const KeySpec& key_spec() const {
    const toml::node* node = table_.get("key");
    if (!node) fail(nullptr, "key", "missing: which control key this input drives");
    const std::optional<std::string> name = node->value<std::string>();
    if (!name) fail(node, "key", "must be a string");
    const KeySpec* spec = control::find_key(*name);
    if (!spec) fail(node, "key", "unknown control key '" + *name + "'");
    return *spec;
  }

  Binding::Action action() const {
    const toml::node* node = table_.get("action");
    if (!node) fail(nullptr, "action", "missing: step, cycle, toggle or absolute");
    const std::optional<std::string> name = node->value<std::string>();
    if (name == "step") return Binding::Action::Step;
    if (name == "cycle") return Binding::Action::Cycle;
    if (name == "toggle") return Binding::Action::Toggle;
    if (name == "absolute") return Binding::Action::Absolute;
    fail(node, "action", "expected step, cycle, toggle or absolute");
  }

  void require_type(const KeySpec& spec, std::initializer_list<ValueType> types,
                    std::string_view action) const {
    if (std::find(types.begin(), types.end(), spec.type) != types.end()) return;
    fail(table_.get("key"), "key", std::string(action) + " cannot drive " +
                                       std::string(control::type_name(spec.type)) + " key '" +
                                       std::string(spec.key) + "'");
  }

  void forbid(std::string_view field, std::string_view action) const {
    if (const toml::node* node = table_.get(field)) {
      fail(node, field, "not used by action " + std::string(action));
    }
  }

  double number(const toml::node& node, std::string_view field) const {
    const std::optional<double> value =
        node.is_number() ? node.value<double>() : std::nullopt;  // integers convert too
    if (!value || !std::isfinite(*value)) fail(&node, field, "must be a finite number");
    return *value;
  }

  control::Value read_step(Binding& binding) const {
    const KeySpec& spec = *binding.spec;
    require_type(spec, {ValueType::Float, ValueType::Int}, "step");
    forbid("values", "step");
    forbid("input_range", "step");
    const toml::node* step = table_.get("step");
    if (!step) fail(nullptr, "step", "missing: change per detent");
    binding.step = number(*step, "step");
    if (binding.step == 0.0) fail(step, "step", "must not be zero");
    const bool integral = spec.type == ValueType::Int;
    if (integral && binding.step != std::round(binding.step)) {
      fail(step, "step", "must be a whole number for int key " + std::string(spec.key));
    }

    binding.wrap = spec.wraps;
    if (const toml::node* mode = table_.get("mode")) {
      const std::optional<std::string> name = mode->value<std::string>();
      if (name != "wrap" && name != "clamp") fail(mode, "mode", "expected wrap or clamp");
      binding.wrap = *name == "wrap";
      if (binding.wrap && integral) fail(mode, "mode", "wrap needs a float key");
    }

    read_key_range(binding);

    if (!binding.wrap && spec.max_exclusive && binding.hi >= spec.max) {
      fail(table_.get("range"), "range", "clamping needs a high end below " +
                                             control::format_value(spec.max) + " (or mode = \"wrap\")");
    }

    return numeric_initial(binding);
  }

  // `initial` (default: the key's default), checked against the binding's range.
  control::Value numeric_initial(const Binding& binding) const {
    const bool integral = binding.spec->type == ValueType::Int;
    double initial = as_double(binding.spec->default_value);
    if (const toml::node* given = table_.get("initial")) {
      initial = number(*given, "initial");
      const bool inside = initial >= binding.lo &&
                          (binding.wrap ? initial < binding.hi : initial <= binding.hi);
      if (!inside) fail(given, "initial", "outside the range of this input");
      if (integral && initial != std::round(initial)) fail(given, "initial", "must be a whole number");
    }
    return step_value(binding, initial);
  }

  control::Value read_absolute(Binding& binding) const {
    const KeySpec& spec = *binding.spec;
    require_type(spec, {ValueType::Float, ValueType::Int}, "absolute");
    for (std::string_view field : {"step", "mode", "values"}) forbid(field, "absolute");
    read_key_range(binding);
    if (spec.max_exclusive && binding.hi >= spec.max) {
      fail(table_.get("range"), "range", "needs a high end below " + control::format_value(spec.max));
    }
    if (const toml::node* range = table_.get("input_range")) {
      std::tie(binding.input_lo, binding.input_hi) = read_range(*range, "input_range");
      binding.has_input_range = true;
    }
    return numeric_initial(binding);
  }

  control::Value read_cycle(Binding& binding) const {
    const KeySpec& spec = *binding.spec;
    require_type(spec, {ValueType::Enum}, "cycle");
    for (std::string_view field : {"step", "mode", "range", "input_range"}) forbid(field, "cycle");
    if (const toml::node* values = table_.get("values")) {
      const toml::array* names = values->as_array();
      if (!names || names->empty()) fail(values, "values", "expected a non-empty list of names");
      for (const toml::node& entry : *names) {
        const std::optional<std::string> name = entry.value<std::string>();
        if (!name || std::find(spec.choices.begin(), spec.choices.end(), *name) == spec.choices.end()) {
          fail(&entry, "values", "expected one of " + control::describe_range(spec));
        }
        if (std::find(binding.cycle.begin(), binding.cycle.end(), *name) != binding.cycle.end()) {
          fail(&entry, "values", "'" + *name + "' listed twice");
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
    if (const toml::node* given = table_.get("initial")) {
      const std::optional<std::string> name = given->value<std::string>();
      if (!name || std::find(binding.cycle.begin(), binding.cycle.end(), *name) == binding.cycle.end()) {
        fail(given, "initial", "must be one of the cycled values");
      }
      initial = *name;
    }
    return initial;
  }

  control::Value read_toggle(Binding& binding) const {
    require_type(*binding.spec, {ValueType::Bool}, "toggle");
    for (std::string_view field : {"step", "mode", "range", "values", "input_range"}) {
      forbid(field, "toggle");
    }
    if (const toml::node* given = table_.get("initial")) {
      // as_boolean, not value<bool>: toml++ would turn an integer into a bool.
      const toml::value<bool>* value = given->as_boolean();
      if (!value) fail(given, "initial", "must be true or false");
      return value->get();
    }
    return std::get<bool>(binding.spec->default_value);
  }

 private:
  const std::string& file_;
  const std::string& input_;
  const toml::table& table_;
};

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
      const double in_lo = binding.has_input_range ? binding.input_lo : static_cast<double>(event.position_min);
      const double in_hi = binding.has_input_range ? binding.input_hi : static_cast<double>(event.position_max);
      if (!(in_lo < in_hi)) return std::nullopt;  // no range known: nothing sensible to map
      const double fraction = std::clamp((static_cast<double>(event.position) - in_lo) / (in_hi - in_lo), 0.0, 1.0);
      return step_value(binding, binding.lo + fraction * (binding.hi - binding.lo));
    }
  }
  return std::nullopt;
}

}  // namespace

control::Result<Mapping, SourceError> Mapping::parse(std::string_view toml_text,
                                                     const std::string& file) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file);
  } catch (const toml::parse_error& error) {
    return SourceError{file, static_cast<int>(error.source().begin.line), "",
                       std::string(error.description())};
  }
  for (const auto& [name, node] : root) {
    const bool device = std::find(std::begin(kDeviceSections), std::end(kDeviceSections),
                                  name.str()) != std::end(kDeviceSections);
    // [mqtt] is the room publisher's (control/room/mqtt_settings.h), read by the run command.
    if (name.str() != "input" && name.str() != "mqtt" && !device) {
      return SourceError{file, static_cast<int>(node.source().begin.line), std::string(name.str()),
                         "unknown section (expected [input.NAME], [gpio.NAME], [hid.NAME] or "
                         "[evdev.NAME] tables, [camera] or [mqtt])"};
    }
  }
  Mapping mapping;
  const toml::table* inputs = root["input"].as_table();
  if (!inputs) return mapping;
  for (const auto& [name, node] : *inputs) {
    const std::string input(name.str());
    const toml::table* table = node.as_table();
    if (!table) {
      return SourceError{file, static_cast<int>(node.source().begin.line), "input." + input,
                         "expected a table"};
    }
    auto read = BindingReader(file, input, *table).read();
    if (!read) return read.error();
    auto [binding, initial] = std::move(read).value();
    const std::string key(binding.spec->key);
    auto same_key = [&](const control::Assignment& a) { return a.key == key; };
    if (std::none_of(mapping.values_.begin(), mapping.values_.end(), same_key)) {
      mapping.values_.push_back({key, std::move(initial)});
    }
    mapping.bindings_.push_back(std::move(binding));
  }
  // Vocabulary order, so the full state reads the same whatever order the file uses.
  const auto rank = [](const control::Assignment& a) { return control::find_key(a.key); };
  std::sort(mapping.values_.begin(), mapping.values_.end(),
            [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  return mapping;
}

control::Result<Mapping, SourceError> Mapping::load(const std::string& path) {
  auto text = read_source_file(path);
  if (!text) return text.error();
  return parse(text.value(), path);
}

bool Mapping::maps(std::string_view input) const {
  return std::any_of(bindings_.begin(), bindings_.end(),
                     [&](const Binding& b) { return b.input == input; });
}

control::Update Mapping::full_state() const { return values_; }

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
