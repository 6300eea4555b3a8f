#include "hid/descriptor_item_reader.h"

#include <cstdio>
#include <string>

#include "hid/report_descriptor.h"

namespace hatchlight::hid {

namespace {
constexpr std::uint8_t kLongItemPrefix = 0xFE;

std::string hex_byte(std::uint8_t value) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", value);
  return text;
}
}  // namespace

std::int32_t DescriptorItem::signed_data() const {
  switch (data_size) {
    case 1:
      return static_cast<std::int8_t>(data);
    case 2:
      return static_cast<std::int16_t>(data);
    case 4:
      return static_cast<std::int32_t>(data);
    default:
      return 0;
  }
}

std::optional<DescriptorItem> DescriptorItemReader::next() {
  if (position_ >= bytes_.size()) return std::nullopt;
  DescriptorItem item;
  item.offset = position_;
  const std::uint8_t prefix = bytes_[position_];
  const std::size_t remaining = bytes_.size() - position_ - 1;
  auto truncated = [&](std::size_t needed) {
    return DescriptorError("byte " + std::to_string(item.offset) + ": item " + hex_byte(prefix) +
                           " truncated: needs " + std::to_string(needed) +
                           " more bytes, descriptor has " + std::to_string(remaining));
  };
  if (prefix == kLongItemPrefix) {
    if (remaining < 2) throw truncated(2);
    const std::size_t length = bytes_[position_ + 1];
    if (remaining < 2 + length) throw truncated(2 + length);
    item.type = ItemType::long_item;
    item.tag = bytes_[position_ + 2];
    item.data_size = static_cast<std::uint8_t>(length);
    position_ += 3 + length;
    return item;
  }
  static constexpr std::uint8_t kSizes[4] = {0, 1, 2, 4};
  item.data_size = kSizes[prefix & 0x03];
  item.type = static_cast<ItemType>((prefix >> 2) & 0x03);
  item.tag = prefix >> 4;
  if (remaining < item.data_size) throw truncated(item.data_size);
  for (std::size_t i = 0; i < item.data_size; ++i) {
    item.data |= static_cast<std::uint32_t>(bytes_[position_ + 1 + i]) << (8 * i);
  }
  position_ += 1 + item.data_size;
  return item;
}

}  // namespace hatchlight::hid
