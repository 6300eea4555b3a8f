#include "hid/report_decoder.h"

#include <gtest/gtest.h>

namespace hatchlight::hid {
namespace {

using Bytes = std::vector<std::uint8_t>;

DecodedField field(std::uint16_t page, std::uint16_t usage, std::int64_t value,
                   bool relative = false) {
  DecodedField f;
  f.page = page;
  f.usage = usage;
  f.value = value;
  f.relative = relative;
  return f;
}

// Vendor page: fields of 3, 5, 12 and 12 bits then 32 bits, packed LSB first across bytes.
const Bytes kPacked = {
    0x06, 0x00, 0xFF,                          // Usage Page (vendor FF00)
    0x15, 0x00, 0x27, 0xFF, 0xFF, 0xFF, 0x7F,  // Logical 0..2^31-1
    0x09, 0x01, 0x75, 0x03, 0x95, 0x01, 0x81, 0x02, 0x09, 0x02, 0x75,
    0x05, 0x81, 0x02, 0x15, 0x80, 0x25, 0x7F,                          // Logical -128..127: signed
    0x09, 0x03, 0x75, 0x0C, 0x81, 0x02, 0x15, 0x00, 0x26, 0xFF, 0x0F,  // 0..4095: unsigned
    0x09, 0x04, 0x81, 0x02, 0x27, 0xFF, 0xFF, 0xFF, 0xFF,              // 0..2^32-1
    0x09, 0x05, 0x75, 0x20, 0x81, 0x02};

TEST(ReportDecoder, UnalignedFieldsLsbFirst) {
  const ReportDescriptor d = parse_report_descriptor(kPacked);
  // 3 bits = 5, 5 bits = 17, 12 bits = -5 (0xFFB), 12 bits = 0xFFB unsigned, 32 bits.
  // bits: [0..2]=101 [3..7]=10001 [8..19]=0xFFB [20..31]=0xFFB [32..63]=0xDEADBEEF
  const Bytes report = {0x8D, 0xFB, 0xBF, 0xFF, 0xEF, 0xBE, 0xAD, 0xDE};
  const DecodedReport decoded = decode_input_report(d, report);
  EXPECT_EQ(decoded.report_id, 0);
  EXPECT_EQ(decoded.fields, (std::vector<DecodedField>{
                                field(0xFF00, 1, 5), field(0xFF00, 2, 17), field(0xFF00, 3, -5),
                                field(0xFF00, 4, 0xFFB), field(0xFF00, 5, 0xDEADBEEF)}));
}

TEST(ReportDecoder, ShortReportIsRejected) {
  const ReportDescriptor d = parse_report_descriptor(kPacked);
  try {
    decode_input_report(d, Bytes{0x8D, 0xFB, 0xBF, 0xFF, 0xEF, 0xBE, 0xAD});
    FAIL() << "decoded a short report";
  } catch (const ReportDecodeError& error) {
    EXPECT_STREQ(error.what(), "short report: input report 0 has 7 data bytes, its layout needs 8");
  }
}

// Report 1: 2 buttons + 6 bits padding + relative wheel; report 2: 3-slot key array.
const Bytes kTwoReports = {0x05, 0x01, 0x09, 0x06, 0xA1, 0x01, 0x85, 0x01, 0x05, 0x09, 0x19,
                           0x01, 0x29, 0x02, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x02,
                           0x81, 0x02, 0x95, 0x06, 0x81, 0x03,  // padding
                           0x05, 0x01, 0x09, 0x38, 0x15, 0x81, 0x25, 0x7F, 0x75, 0x08, 0x95,
                           0x01, 0x81, 0x06, 0x85, 0x02, 0x05, 0x07, 0x19, 0x00, 0x29, 0x65,
                           0x15, 0x00, 0x25, 0x65, 0x75, 0x08, 0x95, 0x03, 0x81, 0x00,  // key array
                           0xC0};

TEST(ReportDecoder, VariablesWithReportIdAndPaddingSkipped) {
  const ReportDescriptor d = parse_report_descriptor(kTwoReports);
  const DecodedReport decoded = decode_input_report(d, Bytes{0x01, 0xFE, 0xFD});
  EXPECT_EQ(decoded.report_id, 1);
  EXPECT_EQ(decoded.fields,
            (std::vector<DecodedField>{field(9, 1, 0), field(9, 2, 1), field(1, 0x38, -3, true)}));
}

TEST(ReportDecoder, ArrayYieldsTheUsagesPresent) {
  const ReportDescriptor d = parse_report_descriptor(kTwoReports);
  // 0x04 'a', 0x00 no event, 0x80 out of range, and 'a' again in the last slot.
  EXPECT_EQ(decode_input_report(d, Bytes{0x02, 0x04, 0x00, 0x80}).fields,
            (std::vector<DecodedField>{field(7, 4, 1)}));
  EXPECT_EQ(decode_input_report(d, Bytes{0x02, 0x05, 0x2C, 0x04}).fields,
            (std::vector<DecodedField>{field(7, 5, 1), field(7, 0x2C, 1), field(7, 4, 1)}));
  EXPECT_TRUE(decode_input_report(d, Bytes{0x02, 0x00, 0x00, 0x00}).fields.empty());
}

TEST(ReportDecoder, UnknownReportIdIsRejected) {
  const ReportDescriptor d = parse_report_descriptor(kTwoReports);
  EXPECT_THROW(decode_input_report(d, Bytes{0x07, 0x00, 0x00}), ReportDecodeError);
  EXPECT_THROW(decode_input_report(d, Bytes{}), ReportDecodeError);
}

TEST(ReportDecoder, ButtonsAreZeroOrOne) {
  // A button reported in an 8-bit field with a 0..255 range.
  const Bytes bytes = {0x05, 0x09, 0x09, 0x01, 0x09, 0x02, 0x15, 0x00, 0x26,
                       0xFF, 0x00, 0x75, 0x08, 0x95, 0x02, 0x81, 0x02};
  const ReportDescriptor d = parse_report_descriptor(bytes);
  EXPECT_EQ(decode_input_report(d, Bytes{200, 0}).fields,
            (std::vector<DecodedField>{field(9, 1, 1), field(9, 2, 0)}));
}

TEST(ReportDecoder, NullStateOutsideTheLogicalRange) {
  // A hat switch: 0..7 valid, 8..15 means "not pressed".
  const Bytes bytes = {0x05, 0x01, 0x09, 0x39, 0x15, 0x00, 0x25, 0x07, 0x75,
                       0x04, 0x95, 0x01, 0x81, 0x42, 0x75, 0x04, 0x81, 0x03};
  const ReportDescriptor d = parse_report_descriptor(bytes);
  const auto hat = [&](std::uint8_t byte) {
    return decode_input_report(d, Bytes{byte}).fields.at(0);
  };
  EXPECT_FALSE(hat(0x03).is_null);
  EXPECT_EQ(hat(0x03).value, 3);
  EXPECT_TRUE(hat(0x0F).is_null);
}

TEST(ReportDecoder, ResolutionMultiplierTravelsWithTheWheel) {
  const Bytes bytes = {0x05, 0x01, 0x09, 0x02, 0xA1, 0x01, 0xA1, 0x02, 0x09, 0x48, 0x15, 0x00, 0x25,
                       0x01, 0x35, 0x01, 0x45, 0x08, 0x75, 0x08, 0x95, 0x01, 0xB1, 0x02, 0x35, 0x00,
                       0x45, 0x00, 0x09, 0x38, 0x15, 0x81, 0x25, 0x7F, 0x81, 0x06, 0xC0, 0xC0};
  const ReportDescriptor d = parse_report_descriptor(bytes);
  const DecodedField wheel = decode_input_report(d, Bytes{0x10}).fields.at(0);
  EXPECT_EQ(wheel.value, 16);
  EXPECT_TRUE(wheel.relative);
  EXPECT_DOUBLE_EQ(wheel.resolution_multiplier, 8.0);
}

}  // namespace
}  // namespace hatchlight::hid
