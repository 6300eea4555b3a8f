#pragma once
// Turns input events into absolute control updates. The mapping holds the current value of
// every key it drives, so it always sends `light.azimuth=36`, never "+3": a lost or repeated
// message cannot make the exhibit drift. Pure: no I/O except reading the config file.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "control/assignment.h"
#include "control/util/result.h"
#include "control/vocabulary.h"
#include "mapping/input_event.h"
#include "mapping/source_error.h"

namespace hatchlight::mapping {

// How one input drives one control key.
struct Binding {
  enum class Action {
    Step,      // Turn: add `step` per detent (Float/Int keys), wrapping or clamping in [lo, hi]
    Cycle,     // Press: advance an Enum key through `cycle`
    Toggle,    // Press: flip a Bool key
    Absolute,  // Position: map the reading's range linearly onto [lo, hi] (Float/Int keys)
  };
  std::string input;
  const control::KeySpec* spec = nullptr;
  Action action = Action::Step;
  double step = 0.0;
  bool wrap = false;
  double lo = 0.0;
  double hi = 0.0;
  std::vector<std::string> cycle = {};
  // Cycle/Toggle: which press fires it (a short Press, or a LongPress of the same button).
  mapping::InputEvent::Kind trigger = mapping::InputEvent::Kind::Press;
  // Absolute: the reading's range; when not configured, the range the event carries.
  bool has_input_range = false;
  double input_lo = 0.0;
  double input_hi = 0.0;
};

// Top-level tables of inputd.toml that describe devices, not bindings (read by the daemon's
// device config); the mapping accepts and skips them.
inline constexpr std::string_view kDeviceSections[] = {"gpio", "hid", "evdev", "camera", "osc"};

class Mapping {
 public:
  // Parses inputd.toml text; `file` is used in error messages only.
  static control::Result<Mapping, SourceError> parse(std::string_view toml_text,
                                                     const std::string& file);
  static control::Result<Mapping, SourceError> load(const std::string& path);

  // The absolute updates `event` causes, over every binding of its input; empty when nothing
  // changes or the input is unmapped.
  control::Update apply(const InputEvent& event);
  // Every driven key with its current value: what a (re)connect sends first.
  control::Update full_state() const;
  // Absolute values from outside the bindings (show control over OSC), already checked against
  // the vocabulary: each key takes its value, a key no binding drives joins the state, and a
  // binding goes on from there (the last writer wins per key, whichever input it was). Returns
  // the assignments that changed a value.
  control::Update assign(const control::Update& update);

  // Takes the values of `previous` (an earlier mapping's full_state) for the keys both drive,
  // held to this mapping's ranges: a re-read config keeps the knobs where they were.
  void carry_over(const control::Update& previous);

  bool maps(std::string_view input) const;
  const std::vector<Binding>& bindings() const { return bindings_; }

 private:
  std::vector<Binding> bindings_;
  control::Update values_;  // one entry per distinct driven key, in vocabulary order
};

}  // namespace hatchlight::mapping
