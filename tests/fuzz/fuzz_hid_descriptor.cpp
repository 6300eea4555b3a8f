// HID report descriptor parser and report decoder: the first byte splits the input into a
// descriptor and a report; both are parsed/decoded or rejected with their error types.
#include <cstddef>
#include <cstdint>
#include <span>

#include "hid/report_decoder.h"
#include "hid/report_descriptor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hatchlight::hid;
  if (size < 1) return 0;
  std::size_t descriptor_size = data[0] < size - 1 ? data[0] : size - 1;
  std::span<const std::uint8_t> descriptor_bytes(data + 1, descriptor_size);
  std::span<const std::uint8_t> report(data + 1 + descriptor_size, size - 1 - descriptor_size);
  try {
    ReportDescriptor descriptor = parse_report_descriptor(descriptor_bytes);
    decode_input_report(descriptor, report);
  } catch (const DescriptorError&) {
  } catch (const ReportDecodeError&) {
  }
  return 0;
}
