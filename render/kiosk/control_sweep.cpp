#include "kiosk/control_sweep.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <spdlog/fmt/fmt.h>

#include "control/assignment.h"
#include "control/vocabulary.h"

namespace hatchlight::app {

namespace {

[[noreturn]] void fail(const std::string& text, const std::string& message) {
  throw std::runtime_error("--sweep " + text + ": " + message);
}

// One end of the sweep, all of `part` a finite number and within the key's range unless it wraps.
double read_end(const std::string& text, const control::KeySpec& spec, const std::string& part,
                const char* name) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
  if (part.empty() || error != std::errc() || end != part.data() + part.size() ||
      !std::isfinite(value)) {
    fail(text, std::string(name) + ": expected a number, got '" + part + "'");
  }
  if (!spec.wraps) {
    // The contract's own check, so the message is the one `--set` and the socket give.
    const control::Result<control::Assignment> checked =
        control::parse_assignment(std::string(spec.key) + "=" + part);
    if (!checked) fail(text, std::string(name) + ": " + checked.error().message);
  }
  return value;
}

}  // namespace

ControlSweep parse_control_sweep(const std::string& text) {
  const std::size_t equals = text.find('=');
  const std::size_t colon = text.find(':', equals == std::string::npos ? 0 : equals);
  if (equals == std::string::npos || colon == std::string::npos) fail(text, "expected KEY=FROM:TO");
  ControlSweep sweep{text.substr(0, equals), 0.0, 0.0};
  const control::KeySpec* spec = control::find_key(sweep.key);
  if (spec == nullptr || spec->type != control::ValueType::Float) {
    fail(text, sweep.key + ": not a float control key");
  }
  sweep.from = read_end(text, *spec, text.substr(equals + 1, colon - equals - 1), "FROM");
  sweep.to = read_end(text, *spec, text.substr(colon + 1), "TO");
  return sweep;
}

std::string swept_assignment(const ControlSweep& sweep, int frame, int frames) {
  const double t = frames > 1 ? double(frame) / double(frames) : 0.0;
  // Kept between the ends, which were checked, whatever the rounding.
  double value = std::clamp(sweep.from + (sweep.to - sweep.from) * t,
                            std::min(sweep.from, sweep.to), std::max(sweep.from, sweep.to));
  const control::KeySpec* spec = control::find_key(sweep.key);
  if (spec->wraps) {
    const double span = spec->max - spec->min;
    value = spec->min + std::fmod(std::fmod(value - spec->min, span) + span, span);
  }
  return sweep.key + "=" + fmt::format("{}", value);
}

}  // namespace hatchlight::app
