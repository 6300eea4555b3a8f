#pragma once
// HID report descriptors (HID 1.11, section 6.2.2), parsed into report layouts.
// Pure: bytes in, plain values out; no device headers. Every malformed descriptor
// ends in a DescriptorError naming the byte offset and the item; memory use is
// bounded by the descriptor's own length.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

namespace hatchlight::hid {

enum class ReportKind : std::uint8_t { input, output, feature };

// Extended usage: page in the high 16 bits, usage ID in the low 16.
using ExtendedUsage = std::uint32_t;
constexpr ExtendedUsage extended_usage(std::uint16_t page, std::uint16_t id) {
  return (static_cast<ExtendedUsage>(page) << 16) | id;
}
constexpr std::uint16_t usage_page_of(ExtendedUsage usage) {
  return static_cast<std::uint16_t>(usage >> 16);
}
constexpr std::uint16_t usage_id_of(ExtendedUsage usage) {
  return static_cast<std::uint16_t>(usage & 0xFFFF);
}

namespace usage_pages {
constexpr std::uint16_t generic_desktop = 0x01;
constexpr std::uint16_t button = 0x09;
}  // namespace usage_pages
constexpr ExtendedUsage kResolutionMultiplier = extended_usage(usage_pages::generic_desktop, 0x48);

struct UsageRange {
  ExtendedUsage first = 0;
  ExtendedUsage last = 0;  // inclusive
  bool operator==(const UsageRange&) const = default;
};

struct Collection {
  std::uint8_t type = 0;  // 0 physical, 1 application, 2 logical, 3 report, ...
  ExtendedUsage usage = 0;
  std::optional<std::size_t> parent;  // index into ReportDescriptor::collections
};
constexpr std::uint8_t kLogicalCollection = 2;

// One Input, Output or Feature item: `count` elements of `bit_size` bits each.
struct ReportField {
  ReportKind kind = ReportKind::input;
  std::uint8_t report_id = 0;
  std::uint32_t bit_offset = 0;  // from the start of the report data, after any report ID byte
  std::uint32_t bit_size = 0;    // 1..32
  std::uint32_t count = 0;
  bool is_constant = false;
  bool is_variable = false;  // otherwise an array of usage indices
  bool is_relative = false;
  bool has_null_state = false;
  // 64-bit: a maximum is read unsigned when the minimum is >= 0 (see the parser).
  std::int64_t logical_minimum = 0;
  std::int64_t logical_maximum = 0;
  std::int64_t physical_minimum = 0;
  std::int64_t physical_maximum = 0;
  std::uint32_t unit = 0;
  std::int32_t unit_exponent = 0;
  std::vector<UsageRange> usages;         // in declaration order
  std::optional<std::size_t> collection;  // innermost open collection
  // Counts per detent from a Resolution Multiplier in the same logical collection,
  // taken at its maximum (what Linux programs into the device); 1 when there is none.
  double resolution_multiplier = 1.0;

  std::uint64_t usage_count() const;
  // The index-th usage over all ranges, if there is one.
  std::optional<ExtendedUsage> usage_at(std::uint64_t index) const;
  // Usage of variable element i: the i-th usage, the last one repeating (HID 6.2.2.8).
  ExtendedUsage variable_usage(std::uint32_t element) const;
};

struct ReportLayout {
  ReportKind kind = ReportKind::input;
  std::uint8_t report_id = 0;
  std::uint32_t bit_length = 0;  // data bits, without the report ID byte
};

struct ReportDescriptor {
  bool uses_report_ids = false;
  std::vector<Collection> collections;
  std::vector<ReportField> fields;    // in descriptor order
  std::vector<ReportLayout> reports;  // in order of first appearance

  const ReportLayout* find_report(ReportKind kind, std::uint8_t report_id) const;
};

// What the parser accepts; the defaults follow the Linux HID core's own limits.
struct DescriptorLimits {
  std::uint32_t max_report_bytes = 16384;  // HID_MAX_BUFFER_SIZE
  std::size_t max_push_depth = 16;
  std::size_t max_collection_depth = 32;
};

class DescriptorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

ReportDescriptor parse_report_descriptor(std::span<const std::uint8_t> bytes,
                                         const DescriptorLimits& limits = {});

}  // namespace hatchlight::hid
