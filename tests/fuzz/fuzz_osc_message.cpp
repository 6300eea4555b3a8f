// OSC datagrams (show control, hatchlight-inputd [osc]): any bytes go through the daemon's own
// decode path (liblo's lo_message_deserialise, then the vocabulary). A message that decodes
// re-encodes to bytes that decode to the same bytes again; a set that is admitted holds only
// values the vocabulary accepts; a refusal's log line is printable. Never crashes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <variant>

#include "control/vocabulary.h"
#include "osc/osc_commands.h"
#include "osc/osc_datagram.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hatchlight;
  control::Result<osc::OscMessage> message = osc::decode_datagram(std::span(data, size));
  if (!message) return 0;
  const std::vector<std::uint8_t> encoded = osc::encode_datagram(message.value());
  control::Result<osc::OscMessage> again = osc::decode_datagram(encoded);
  if (!again || osc::encode_datagram(again.value()) != encoded) std::abort();

  control::Result<osc::OscCommand> command = osc::interpret(message.value());
  if (!command) {
    for (const char c :
         osc::describe_rejection("127.0.0.1:1", message.value().address, command.error())) {
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
        std::abort();
      }
    }
    return 0;
  }
  if (const auto* set = std::get_if<osc::SetCommand>(&command.value())) {
    for (const control::Assignment& assignment : set->update) {
      const control::KeySpec* spec = control::find_key(assignment.key);
      if (!spec || control::check_value(*spec, assignment.value)) std::abort();
    }
  }
  return 0;
}
