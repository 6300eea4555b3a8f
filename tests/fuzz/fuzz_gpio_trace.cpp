// GPIO edge traces: parsed or rejected with a GpioTraceError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "gpio/gpio_trace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    hatchlight::gpio::parse_gpio_trace(in, "fuzz.trace");
  } catch (const hatchlight::gpio::GpioTraceError&) {
  }
  return 0;
}
