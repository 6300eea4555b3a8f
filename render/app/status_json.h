#pragma once
// `hatchlight ctl status --json`: the status reply as one JSON object for scripts. A value that
// is a whole finite number becomes a JSON number (fps, frame times, counts); every other value
// stays a string, as the reply spelled it.
#include <string>
#include <vector>

#include "control/protocol.h"

namespace hatchlight::app {

// One line, no trailing newline: {"fps":60,"technique":"pcf",...} in the reply's field order.
std::string status_json(const std::vector<control::ReplyField>& fields);

}  // namespace hatchlight::app
