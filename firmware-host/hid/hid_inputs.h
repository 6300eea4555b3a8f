#pragma once
// A HID controller's decoded reports as input events. Each route names a usage and the input
// it drives:
//   relative usage (Dial, Wheel)  -> Turn, counts / counts_per_detent (remainders carried over)
//   absolute usage (X, Slider, …) -> Position with the field's logical range, on change only
//   absolute usage with a wrapping-counter quirk (a jog wheel that counts mod N) -> Turn
//   Button page                   -> Press / Release on change (absent from an array = up)
// Pure: the hidapi backend hands it reports and their times; tests hand it recordings.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hid/report_decoder.h"
#include "hid/report_descriptor.h"
#include "mapping/input_event.h"

namespace hatchlight::hid {

struct HidRoute {
  ExtendedUsage usage = 0;
  std::string input;
  // Relative: counts per detent; 0 takes the descriptor's Resolution Multiplier.
  double counts_per_detent = 0.0;
  // Absolute read as a counter that wraps after this many values (0: a plain position).
  std::int64_t wrap_modulus = 0;
};

// Whether the descriptor has an input field for `usage` (how an unknown controller is
// recognised by what it reports).
bool declares_input_usage(const ReportDescriptor& descriptor, ExtendedUsage usage);

class HidInputs {
 public:
  // Routes whose usage the descriptor lacks are kept but never fire.
  HidInputs(const ReportDescriptor& descriptor, std::vector<HidRoute> routes);

  std::vector<mapping::TimedInput> on_report(const DecodedReport& report, std::int64_t t_ns);

 private:
  struct RouteState {
    HidRoute route;
    std::set<std::uint8_t> report_ids = {};  // the input reports that carry the usage
    bool is_relative = false;
    std::int64_t logical_minimum = 0;
    std::int64_t logical_maximum = 0;
    double counts_per_detent = 1.0;
    double pending_counts = 0.0;            // relative: counts not yet a whole detent
    std::optional<std::int64_t> last = {};  // absolute/button: last value seen
  };
  void route_report(RouteState& state, const DecodedReport& report, std::int64_t t_ns,
                    std::vector<mapping::TimedInput>& out);

  std::vector<RouteState> routes_;
};

}  // namespace hatchlight::hid
