#pragma once
// Splits a report descriptor into items (HID 1.11, 6.2.2.2): short items with 0, 1, 2
// or 4 data bytes, and long items (prefix 0xFE), which carry no standard meaning and
// are returned so the parser can skip them. A truncated item is a DescriptorError.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace hatchlight::hid {

enum class ItemType : std::uint8_t { main = 0, global = 1, local = 2, reserved = 3, long_item = 4 };

struct DescriptorItem {
  std::size_t offset = 0;  // of the prefix byte
  ItemType type = ItemType::main;
  std::uint8_t tag = 0;
  std::uint8_t data_size = 0;  // bytes
  std::uint32_t data = 0;      // little-endian, zero-extended (0 for long items)

  // The data as a two's-complement number of data_size bytes.
  std::int32_t signed_data() const;
};

class DescriptorItemReader {
 public:
  explicit DescriptorItemReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::optional<DescriptorItem> next();

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t position_ = 0;
};

}  // namespace hatchlight::hid
