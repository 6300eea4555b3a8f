// Room payloads (MQTT): any bytes either parse into a control message or kiosk status that
// re-encodes to one parsing equal, or are rejected. Never crashes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "control/room/room_payload.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hatchlight::control::room;
  std::string_view payload(reinterpret_cast<const char*>(data), size);
  auto control = parse_control_payload(payload);
  if (control) {
    auto again = parse_control_payload(encode_control_payload(control.value()));
    if (!again || !(again.value() == control.value())) std::abort();
  }
  auto status = parse_status_payload(payload);
  if (status) {
    auto again = parse_status_payload(encode_status_payload(status.value()));
    if (!again || !(again.value() == status.value())) std::abort();
  }
  return 0;
}
