#pragma once
// Text traces of encoder edges, for replay and tests. One event a line:
//   <t_ns> <A|B|SW> <rising|falling>
// `#` starts a comment anywhere on a line. An optional `init A=<0|1> B=<0|1> SW=<0|1>`
// line (any subset, before the first event) sets the start levels; the default is all 1.
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpio/edge_event.h"

namespace hatchlight::gpio {

struct GpioTrace {
  LineLevels initial;
  std::vector<EdgeEvent> events;  // in file order, never sorted
};

// Message: "<source>:<line>: <field>: <what is wrong>".
class GpioTraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

GpioTrace parse_gpio_trace(std::istream& in, const std::string& source_name);

}  // namespace hatchlight::gpio
