#pragma once
// A configured HID controller on an open hidraw node: reports, stamped with CLOCK_MONOTONIC
// when read (hidraw gives no timestamp of its own), decoded and routed to inputs.
#include <memory>
#include <optional>

#include "hid/hid_inputs.h"
#include "hid/hidraw_node.h"
#include "inputd/device_config.h"
#include "inputd/event_source.h"

namespace hatchlight::inputd {

// The routes `device` gets on a controller with this descriptor and these ids, quirks
// applied; std::nullopt when the controller is not the configured one (other ids, or none
// of the configured usages).
std::optional<std::vector<hid::HidRoute>> hid_routes_for(const HidControllerDevice& device,
                                                         const hid::ReportDescriptor& descriptor,
                                                         std::uint16_t vendor_id,
                                                         std::uint16_t product_id);

class HidSource : public EventSource {
 public:
  HidSource(hid::HidrawNode node, hid::ReportDescriptor descriptor,
            std::vector<hid::HidRoute> routes);

  std::vector<int> fds() const override { return {node_.fd()}; }
  std::vector<mapping::TimedInput> on_readable(std::int64_t now_ns) override;
  bool gone() const override { return gone_; }
  const std::string& node() const override { return node_.info().path; }

 private:
  hid::HidrawNode node_;
  hid::ReportDescriptor descriptor_;
  hid::HidInputs inputs_;
  bool gone_ = false;
  bool warned_bad_report_ = false;  // a malformed report is logged once per device
};

}  // namespace hatchlight::inputd
