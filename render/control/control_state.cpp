#include "control/control_state.h"

#include <algorithm>
#include <stdexcept>

namespace hatchlight::control {

bool ChangeSet::contains(std::string_view key) const {
  for (std::string_view changed : keys_) {
    if (changed == key) return true;
  }
  return false;
}

bool ChangeSet::any_with_prefix(std::string_view prefix) const {
  for (std::string_view changed : keys_) {
    if (changed.starts_with(prefix)) return true;
  }
  return false;
}

ControlState::ControlState() {
  for (const KeySpec& spec : vocabulary()) values_.push_back(spec.default_value);
}

Result<ChangeSet> ControlState::apply(const Update& update) {
  // Validate everything before touching anything: a rejected update leaves no trace.
  std::vector<std::size_t> indices;
  indices.reserve(update.size());
  for (const Assignment& assignment : update) {
    const KeySpec* spec = find_key(assignment.key);
    if (!spec) return Error{assignment.key, "unknown key"};
    if (std::optional<Error> error = check_value(*spec, assignment.value)) return *error;
    const std::size_t index = static_cast<std::size_t>(spec - vocabulary().data());
    if (std::optional<Error> error = check_limited_choice(index, assignment.value)) return *error;
    for (std::size_t seen : indices) {
      if (seen == index) return Error{assignment.key, "key given twice"};
    }
    indices.push_back(index);
  }
  ChangeSet changes;
  for (std::size_t i = 0; i < update.size(); ++i) {
    Value& current = values_[indices[i]];
    if (current == update[i].value) continue;
    current = update[i].value;
    changes.add(vocabulary()[indices[i]].key);
  }
  if (!changes.empty()) ++change_count_;
  return changes;
}

void ControlState::limit_choices(std::string_view key, std::vector<std::string> names) {
  const std::size_t index = index_of(key);
  if (!vocabulary()[index].open_choices || names.empty()) {
    throw std::logic_error("limit_choices: '" + std::string(key) +
                           "' is not an open enum key, or no names were given");
  }
  std::erase_if(limited_choices_, [&](const auto& limit) { return limit.first == index; });
  const std::string& current = std::get<std::string>(values_[index]);
  if (std::find(names.begin(), names.end(), current) == names.end()) {
    values_[index] = names.front();
    ++change_count_;
  }
  limited_choices_.emplace_back(index, std::move(names));
}

std::optional<Error> ControlState::check_limited_choice(std::size_t index,
                                                        const Value& value) const {
  for (const auto& [limited, names] : limited_choices_) {
    if (limited != index) continue;
    const std::string& name = std::get<std::string>(value);
    if (std::find(names.begin(), names.end(), name) != names.end()) return std::nullopt;
    std::string listed;
    for (const std::string& allowed : names) listed += (listed.empty() ? "" : "|") + allowed;
    return Error{std::string(vocabulary()[index].key),
                 "unknown value '" + name + "', expected " + listed};
  }
  return std::nullopt;
}

std::size_t ControlState::index_of(std::string_view key) const {
  const KeySpec* spec = find_key(key);
  if (!spec) throw std::logic_error("unknown control key '" + std::string(key) + "'");
  return static_cast<std::size_t>(spec - vocabulary().data());
}

const Value& ControlState::value(std::string_view key) const { return values_[index_of(key)]; }

namespace {
template <class T>
const T& typed(const Value& value, std::string_view key, std::string_view wanted) {
  const T* v = std::get_if<T>(&value);
  if (!v) {
    throw std::logic_error("control key '" + std::string(key) + "' is not " + std::string(wanted));
  }
  return *v;
}
}  // namespace

double ControlState::number(std::string_view key) const {
  return typed<double>(value(key), key, "a float");
}

std::int64_t ControlState::integer(std::string_view key) const {
  return typed<std::int64_t>(value(key), key, "an int");
}

bool ControlState::boolean(std::string_view key) const {
  return typed<bool>(value(key), key, "a bool");
}

const std::string& ControlState::text(std::string_view key) const {
  return typed<std::string>(value(key), key, "an enum");
}

Update ControlState::values(std::span<const std::string> keys) const {
  Update update;
  for (const std::string& key : keys) update.push_back({key, value(key)});
  return update;
}

Update ControlState::snapshot() const {
  Update update;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    update.push_back({std::string(vocabulary()[i].key), values_[i]});
  }
  return update;
}

std::string ControlState::encode_all() const { return encode_update(snapshot()); }

}  // namespace hatchlight::control
