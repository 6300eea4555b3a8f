#pragma once
// libgpiod 1.6 backend: requests an encoder's A, B and SW lines for both-edge events
// with pull-ups and hands out plain EdgeEvent values. Built only with libgpiod.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "gpio/edge_event.h"

struct gpiod_chip;
struct gpiod_line;

namespace hatchlight::gpio {

struct EncoderPins {
  std::string chip = "gpiochip0";  // name, path or number, as gpiod_chip_open_lookup takes it
  unsigned a = 0;
  unsigned b = 0;
  std::optional<unsigned> sw;  // the push switch, where the knob has one
};

class GpiodEncoderLines {
 public:
  // Throws std::runtime_error naming the chip or line that could not be had.
  explicit GpiodEncoderLines(const EncoderPins& pins);
  ~GpiodEncoderLines();
  GpiodEncoderLines(const GpiodEncoderLines&) = delete;
  GpiodEncoderLines& operator=(const GpiodEncoderLines&) = delete;

  // Levels read right after the request, the decoder's starting state.
  LineLevels levels_at_start() const { return levels_at_start_; }
  // For a caller's own poll loop: readable means wait_for_edges(0) has events.
  std::vector<int> event_fds() const;
  // Waits up to timeout_ms (-1: forever) on all lines; returns the edges in time order.
  std::vector<EdgeEvent> wait_for_edges(int timeout_ms);

 private:
  gpiod_chip* chip_ = nullptr;
  std::array<gpiod_line*, 3> lines_{};  // indexed like EncoderLine; sw nullptr when not wired
  LineLevels levels_at_start_;
};

}  // namespace hatchlight::gpio
