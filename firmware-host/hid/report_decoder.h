#pragma once
// Decodes one raw input report with its parsed descriptor into plain field values.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "hid/report_descriptor.h"

namespace hatchlight::hid {

struct DecodedField {
  std::uint16_t page = 0;
  std::uint16_t usage = 0;
  std::int64_t value = 0;  // logical value; 1 for a usage present in an array; buttons 0/1
  bool relative = false;
  bool is_null = false;  // a Null State field outside its logical range: no value this time
  double resolution_multiplier = 1.0;  // counts per detent, for wheels and dials
  bool operator==(const DecodedField&) const = default;
};

struct DecodedReport {
  std::uint8_t report_id = 0;  // 0 when the device uses no report IDs
  // Every non-constant field: variables element by element, arrays as the usages present.
  std::vector<DecodedField> fields;
};

class ReportDecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `report` is what the device sent, report ID byte first when the descriptor uses IDs.
// Throws ReportDecodeError for an unknown report ID or a report shorter than its layout.
DecodedReport decode_input_report(const ReportDescriptor& descriptor,
                                  std::span<const std::uint8_t> report);

}  // namespace hatchlight::hid
