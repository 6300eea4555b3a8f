#pragma once
// `key=value` pairs: the unit of every update, on the wire and on command lines (`--set K=V`).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "control/util/result.h"
#include "control/vocabulary.h"

namespace hatchlight::control {

struct Assignment {
  std::string key;
  Value value;
  bool operator==(const Assignment&) const = default;
};

// Tokens quoted back in errors are cut short so an error reply stays one short line.
inline constexpr std::size_t kQuotedTokenMaxBytes = 64;

// An ordered set of assignments, applied together (all or nothing).
using Update = std::vector<Assignment>;

// Parses "light.azimuth=35" against the vocabulary. Errors name the key, or the whole token
// when it has no '='.
Result<Assignment> parse_assignment(std::string_view token);

// "light.azimuth=35"
std::string encode_assignment(const Assignment& assignment);

// "k=v k=v ..." (single spaces, in the update's order)
std::string encode_update(const Update& update);

}  // namespace hatchlight::control
