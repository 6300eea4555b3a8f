// inputd.toml mapping config: parsed or rejected with a SourceError; a parsed mapping gives
// its full state without crashing.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mapping/mapping.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto mapping = hatchlight::mapping::Mapping::parse(text, "fuzz.toml");
  if (mapping) mapping.value().full_state();
  return 0;
}
