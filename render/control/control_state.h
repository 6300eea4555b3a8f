#pragma once
// The renderer's control state: one typed value for every vocabulary key. It starts at the
// defaults and only ever changes through apply(), which is all-or-nothing, so the renderer
// always holds a complete, valid state (the last good one) whatever a client sends.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "control/assignment.h"
#include "control/util/result.h"
#include "control/vocabulary.h"

namespace hatchlight::control {

// The keys an apply() actually changed (a value equal to the current one is not a change),
// so the renderer re-runs only the passes that read them.
class ChangeSet {
 public:
  void add(std::string_view key) { keys_.push_back(key); }
  bool empty() const { return keys_.empty(); }
  bool contains(std::string_view key) const;
  // True when any changed key starts with `prefix` (e.g. "light." or "outline.").
  bool any_with_prefix(std::string_view prefix) const;
  // Views into the vocabulary table: valid for the program's lifetime.
  const std::vector<std::string_view>& keys() const { return keys_; }

 private:
  std::vector<std::string_view> keys_;
};

class ControlState {
 public:
  ControlState();  // every key at its default

  // Validates every assignment first (known key, right type, in range, finite, no key twice);
  // on any error nothing changes and the error names the offending key.
  Result<ChangeSet> apply(const Update& update);

  // Typed getters. Asking for an unknown key or with the wrong type is a programming error:
  // they throw std::logic_error.
  const Value& value(std::string_view key) const;
  double number(std::string_view key) const;            // Float keys
  std::int64_t integer(std::string_view key) const;     // Int keys
  bool boolean(std::string_view key) const;             // Bool keys
  const std::string& text(std::string_view key) const;  // Enum keys

  // The current values of `keys` (which must be vocabulary keys), in the given order.
  Update values(std::span<const std::string> keys) const;
  // Every key, in vocabulary order.
  Update snapshot() const;
  // "k=v k=v ..." for every key, in vocabulary order: a full-state message body.
  std::string encode_all() const;

  // Holds an open Enum key (KeySpec::open_choices) to `names` (not empty): the styles this
  // renderer loaded. apply() refuses any other name from then on; a value not among them
  // moves to the first. Copies of the state keep the limit.
  void limit_choices(std::string_view key, std::vector<std::string> names);

  // Incremented by every apply() that changed at least one value.
  std::uint64_t change_count() const { return change_count_; }

 private:
  std::size_t index_of(std::string_view key) const;
  std::optional<Error> check_limited_choice(std::size_t index, const Value& value) const;

  std::vector<Value> values_;  // parallel to vocabulary()
  // Per open Enum key limited by limit_choices: its vocabulary index and the names allowed.
  std::vector<std::pair<std::size_t, std::vector<std::string>>> limited_choices_;
  std::uint64_t change_count_ = 0;
};

}  // namespace hatchlight::control
