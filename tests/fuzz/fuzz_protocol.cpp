// Control protocol: any line either parses into a request/reply that re-encodes to an equal
// one (the parse/encode inverse property of protocol.h), or is rejected. Never crashes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "control/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hatchlight::control;
  std::string_view line(reinterpret_cast<const char*>(data), size);
  auto request = parse_request(line);
  if (request) {
    auto again = parse_request(encode_request(request.value()));
    if (!again || !(again.value() == request.value())) std::abort();
  }
  auto reply = parse_reply(line);
  if (reply) {
    auto again = parse_reply(encode_reply(reply.value()));
    if (!again || !(again.value() == reply.value())) std::abort();
  }
  return 0;
}
