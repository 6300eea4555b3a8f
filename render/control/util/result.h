#pragma once
// A value or an error that names the offending field. The contract library reports every
// rejection this way so that replies, CLI messages and config errors can all say *what* was wrong.
#include <string>
#include <utility>
#include <variant>

namespace hatchlight::control {

struct Error {
  std::string field;    // the key or token that was rejected ("light.azimuth", "seq", "line", ...)
  std::string message;  // human-readable, one line
  bool operator==(const Error&) const = default;
};

template <class T, class E = Error>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}
  Result(E error) : state_(std::in_place_index<1>, std::move(error)) {}

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  const T& value() const& { return std::get<0>(state_); }
  T& value() & { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  const E& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, E> state_;
};

// For operations that produce nothing but may fail.
using Status = Result<std::monostate>;
inline Status success() { return std::monostate{}; }

}  // namespace hatchlight::control
