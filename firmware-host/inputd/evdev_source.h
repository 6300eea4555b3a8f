#pragma once
// A configured evdev device (PowerMate, rotary-encoder or gpio-key overlay) on an open
// /dev/input/event* node; its kernel timestamps (CLOCK_MONOTONIC) become the inputs' times.
#include "evdev/evdev_inputs.h"
#include "evdev/evdev_node.h"
#include "inputd/device_config.h"
#include "inputd/event_source.h"

namespace hatchlight::inputd {

// Whether a node with this name and these ids is the configured device.
bool evdev_matches(const EvdevInputDevice& device, const evdev::EvdevInfo& info);
// Routes for `device` on that node, quirks applied.
evdev::EvdevRoutes evdev_routes_for(const EvdevInputDevice& device, const evdev::EvdevInfo& info);

class EvdevSource : public EventSource {
 public:
  EvdevSource(evdev::EvdevNode node, evdev::EvdevRoutes routes)
      : node_(std::move(node)), inputs_(std::move(routes)) {}

  std::vector<int> fds() const override { return {node_.fd()}; }
  std::vector<mapping::TimedInput> on_readable(std::int64_t now_ns) override;
  bool gone() const override { return gone_; }
  const std::string& node() const override { return node_.info().path; }

 private:
  evdev::EvdevNode node_;
  evdev::EvdevInputs inputs_;
  bool gone_ = false;
};

}  // namespace hatchlight::inputd
