#pragma once
// An error in a config or data file, naming where it is, so a kiosk installer can fix it. Both
// programs report their files' errors this way (the TOML reader, control/util/toml_reader.h,
// and the daemon's timelines).
#include <string>

namespace hatchlight::util {

struct SourceError {
  std::string file;
  int line = 0;       // 1-based; 0 when the file as a whole is at fault (e.g. unreadable)
  std::string field;  // the offending key or token, dotted ("input.knob0.step"); may be empty
  std::string message;

  // "config/inputd.toml:12: input.knob0.step: must not be zero"
  std::string describe() const;
};

}  // namespace hatchlight::util
