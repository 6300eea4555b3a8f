#include "gpio/gpiod_encoder_lines.h"

#include <gpiod.h>
#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hatchlight::gpio {

namespace {
constexpr const char* kConsumer = "hatchlight-inputd";
constexpr unsigned kEventsPerRead = 16;

std::runtime_error gpio_error(const std::string& what) {
  return std::runtime_error("gpio: " + what + ": " + std::strerror(errno));
}
}  // namespace

GpiodEncoderLines::GpiodEncoderLines(const EncoderPins& pins) {
  chip_ = gpiod_chip_open_lookup(pins.chip.c_str());
  if (chip_ == nullptr) throw gpio_error("cannot open chip '" + pins.chip + "'");
  const std::array<std::optional<unsigned>, 3> offsets = {pins.a, pins.b, pins.sw};
  const gpiod_line_request_config config = {kConsumer, GPIOD_LINE_REQUEST_EVENT_BOTH_EDGES,
                                            GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP};
  std::array<int, 3> levels{1, 1, 1};  // an unwired switch reads as released (pulled up)
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (!offsets[i]) continue;
    gpiod_line* line = gpiod_chip_get_line(chip_, *offsets[i]);
    if (line == nullptr || gpiod_line_request(line, &config, 0) != 0 ||
        (levels[i] = gpiod_line_get_value(line)) < 0) {
      const auto error = gpio_error("cannot request line " + std::to_string(*offsets[i]) + " on '" +
                                    pins.chip + "'");
      gpiod_chip_close(chip_);  // also releases the lines requested so far
      throw error;
    }
    lines_[i] = line;
  }
  levels_at_start_ = {levels[0] == 1, levels[1] == 1, levels[2] == 1};
}

GpiodEncoderLines::~GpiodEncoderLines() { gpiod_chip_close(chip_); }

std::vector<int> GpiodEncoderLines::event_fds() const {
  std::vector<int> fds;
  for (gpiod_line* line : lines_) {
    if (line != nullptr) fds.push_back(gpiod_line_event_get_fd(line));
  }
  return fds;
}

std::vector<EdgeEvent> GpiodEncoderLines::wait_for_edges(int timeout_ms) {
  std::array<pollfd, 3> polls{};
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    // poll() skips negative fds: an unwired switch is never ready.
    polls[i] = {lines_[i] != nullptr ? gpiod_line_event_get_fd(lines_[i]) : -1, POLLIN, 0};
  }
  if (poll(polls.data(), polls.size(), timeout_ms) < 0) {
    if (errno == EINTR) return {};
    throw gpio_error("poll");
  }
  std::vector<EdgeEvent> edges;
  std::array<gpiod_line_event, kEventsPerRead> events{};
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if ((polls[i].revents & POLLIN) == 0) continue;
    const int count = gpiod_line_event_read_multiple(lines_[i], events.data(), events.size());
    if (count < 0) throw gpio_error("reading events");
    for (int j = 0; j < count; ++j) {
      const auto& ts = events[j].ts;
      edges.push_back(
          {static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec,
           static_cast<EncoderLine>(i),
           events[j].event_type == GPIOD_LINE_EVENT_RISING_EDGE ? Edge::rising : Edge::falling});
    }
  }
  // Lines are read one after another; the kernel timestamps restore the real order.
  std::stable_sort(edges.begin(), edges.end(),
                   [](const EdgeEvent& x, const EdgeEvent& y) { return x.t_ns < y.t_ns; });
  return edges;
}

}  // namespace hatchlight::gpio
