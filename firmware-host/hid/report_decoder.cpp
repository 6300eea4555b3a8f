#include "hid/report_decoder.h"

#include <algorithm>
#include <string>

namespace hatchlight::hid {

namespace {

// Reads `bit_size` (1..32) bits starting at `bit_offset`, least significant bit first,
// the way HID packs fields regardless of byte boundaries.
std::uint32_t read_bits(std::span<const std::uint8_t> data, std::uint32_t bit_offset,
                        std::uint32_t bit_size) {
  std::uint64_t value = 0;
  const std::uint32_t first_byte = bit_offset / 8;
  const std::uint32_t last_byte = (bit_offset + bit_size - 1) / 8;
  for (std::uint32_t i = last_byte + 1; i-- > first_byte;) value = (value << 8) | data[i];
  value >>= bit_offset % 8;
  return static_cast<std::uint32_t>(value & ((std::uint64_t{1} << bit_size) - 1));
}

std::int64_t field_value(const ReportField& field, std::uint32_t raw) {
  // Two's complement only where the logical range says values can be negative.
  if (field.logical_minimum < 0 && ((raw >> (field.bit_size - 1)) & 1) != 0) {
    return static_cast<std::int64_t>(raw) - (std::int64_t{1} << field.bit_size);
  }
  return raw;
}

bool in_logical_range(const ReportField& field, std::int64_t value) {
  return value >= field.logical_minimum && value <= field.logical_maximum;
}

void decode_variable(const ReportField& field, std::span<const std::uint8_t> data,
                     std::vector<DecodedField>& out) {
  for (std::uint32_t i = 0; i < field.count; ++i) {
    const ExtendedUsage usage = field.variable_usage(i);
    DecodedField decoded;
    decoded.page = usage_page_of(usage);
    decoded.usage = usage_id_of(usage);
    decoded.value =
        field_value(field, read_bits(data, field.bit_offset + i * field.bit_size, field.bit_size));
    decoded.relative = field.is_relative;
    decoded.is_null = field.has_null_state && !in_logical_range(field, decoded.value);
    decoded.resolution_multiplier = field.resolution_multiplier;
    if (decoded.page == usage_pages::button && !decoded.is_null)
      decoded.value = decoded.value != 0 ? 1 : 0;
    out.push_back(decoded);
  }
}

void decode_array(const ReportField& field, std::span<const std::uint8_t> data,
                  std::vector<DecodedField>& out) {
  const std::size_t first_of_field = out.size();
  for (std::uint32_t i = 0; i < field.count; ++i) {
    const std::int64_t index =
        field_value(field, read_bits(data, field.bit_offset + i * field.bit_size, field.bit_size));
    if (!in_logical_range(field, index)) continue;  // empty slot
    const auto usage = field.usage_at(static_cast<std::uint64_t>(index - field.logical_minimum));
    // Usage ID 0 is reserved on every page; in an array it means "no control".
    if (!usage || usage_id_of(*usage) == 0) continue;
    DecodedField decoded;
    decoded.page = usage_page_of(*usage);
    decoded.usage = usage_id_of(*usage);
    decoded.value = 1;
    decoded.relative = field.is_relative;
    decoded.resolution_multiplier = field.resolution_multiplier;
    const bool repeated =
        std::any_of(out.begin() + first_of_field, out.end(), [&](const DecodedField& seen) {
          return seen.page == decoded.page && seen.usage == decoded.usage;
        });
    if (!repeated) out.push_back(decoded);
  }
}

}  // namespace

DecodedReport decode_input_report(const ReportDescriptor& descriptor,
                                  std::span<const std::uint8_t> report) {
  DecodedReport decoded;
  std::span<const std::uint8_t> data = report;
  if (descriptor.uses_report_ids) {
    if (report.empty()) throw ReportDecodeError("empty report: expected a report ID byte");
    decoded.report_id = report[0];
    data = report.subspan(1);
  }
  const ReportLayout* layout = descriptor.find_report(ReportKind::input, decoded.report_id);
  if (layout == nullptr) {
    throw ReportDecodeError("input report ID " + std::to_string(decoded.report_id) +
                            " is not in the descriptor");
  }
  const std::size_t needed_bytes = (layout->bit_length + 7) / 8;
  if (data.size() < needed_bytes) {
    throw ReportDecodeError("short report: input report " + std::to_string(decoded.report_id) +
                            " has " + std::to_string(data.size()) +
                            " data bytes, its layout needs " + std::to_string(needed_bytes));
  }
  for (const ReportField& field : descriptor.fields) {
    if (field.kind != ReportKind::input || field.report_id != decoded.report_id ||
        field.is_constant)
      continue;
    if (field.is_variable) {
      decode_variable(field, data, decoded.fields);
    } else {
      decode_array(field, data, decoded.fields);
    }
  }
  return decoded;
}

}  // namespace hatchlight::hid
