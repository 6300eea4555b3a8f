#pragma once
// An evdev device's events as input events — for devices the kernel already claims (Griffin
// PowerMate, the Raspberry Pi rotary-encoder and gpio-key overlays). Events are collected per
// frame (up to SYN_REPORT): the frame's relative motion on the configured axes becomes one
// Turn, each key change a Press or Release; auto-repeat is ignored. After SYN_DROPPED the
// kernel lost events: the frame is discarded up to the next SYN_REPORT, as the evdev protocol
// says. Pure: the codes come from linux/input-event-codes.h (numbers only, no device API).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mapping/input_event.h"

namespace hatchlight::evdev {

// One struct input_event as plain values, its time in CLOCK_MONOTONIC nanoseconds.
struct EvdevEvent {
  std::int64_t t_ns = 0;
  std::uint16_t type = 0;
  std::uint16_t code = 0;
  std::int32_t value = 0;
};

struct EvdevRoutes {
  std::string turn_input;                // what relative motion drives; empty: ignored
  std::vector<std::uint16_t> turn_axes;  // REL_* codes that count as turning
  std::int32_t counts_per_detent = 1;
  bool invert = false;       // counter-clockwise reports positive
  std::string button_input;  // what any key drives; empty: ignored
};

class EvdevInputs {
 public:
  explicit EvdevInputs(EvdevRoutes routes) : routes_(std::move(routes)) {}

  std::vector<mapping::TimedInput> on_events(std::span<const EvdevEvent> events);

 private:
  void end_frame(std::int64_t t_ns, std::vector<mapping::TimedInput>& out);

  EvdevRoutes routes_;
  std::int64_t frame_counts_ = 0;
  std::int64_t pending_counts_ = 0;  // counts short of a whole detent
  std::vector<mapping::InputEvent> frame_keys_;
  bool dropping_ = false;
};

}  // namespace hatchlight::evdev
