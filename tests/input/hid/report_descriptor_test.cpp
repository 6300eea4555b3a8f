// The descriptor parser on hand-built descriptors, one feature at a time.
#include "hid/report_descriptor.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace hatchlight::hid {
namespace {

using Bytes = std::vector<std::uint8_t>;

ReportDescriptor parse(const Bytes& bytes) { return parse_report_descriptor(bytes); }

std::string error_of(const Bytes& bytes, const DescriptorLimits& limits = {}) {
  try {
    parse_report_descriptor(bytes, limits);
  } catch (const DescriptorError& error) {
    return error.what();
  }
  return "(no error)";
}

// Generic Desktop mouse: 3 buttons, 5 bits padding, X/Y as signed bytes, relative.
const Bytes kMouse = {
    0x05, 0x01, 0x09, 0x02, 0xA1, 0x01,  // Usage Page (GD), Usage (Mouse), Collection (Application)
    0x09, 0x01, 0xA1, 0x00,              //   Usage (Pointer), Collection (Physical)
    0x05, 0x09, 0x19, 0x01, 0x29, 0x03,  //     Usage Page (Button), Usage Min 1, Max 3
    0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x03,  //     Logical 0..1, Size 1, Count 3
    0x81, 0x02,                                      //     Input (Data, Variable, Absolute)
    0x75, 0x05, 0x95, 0x01, 0x81, 0x01,              //     Size 5, Count 1, Input (Constant)
    0x05, 0x01, 0x09, 0x30, 0x09, 0x31,              //     Usage Page (GD), Usage X, Usage Y
    0x15, 0x81, 0x25, 0x7F, 0x75, 0x08, 0x95, 0x02,  //     Logical -127..127, Size 8, Count 2
    0x81, 0x06,                                      //     Input (Data, Variable, Relative)
    0xC0, 0xC0};

TEST(ReportDescriptor, MouseLayout) {
  const ReportDescriptor d = parse(kMouse);
  EXPECT_FALSE(d.uses_report_ids);
  ASSERT_EQ(d.fields.size(), 3u);
  const ReportField& buttons = d.fields[0];
  EXPECT_EQ(buttons.bit_offset, 0u);
  EXPECT_EQ(buttons.bit_size, 1u);
  EXPECT_EQ(buttons.count, 3u);
  EXPECT_TRUE(buttons.is_variable);
  EXPECT_EQ(buttons.usages,
            (std::vector<UsageRange>{{extended_usage(9, 1), extended_usage(9, 3)}}));
  const ReportField& padding = d.fields[1];
  EXPECT_TRUE(padding.is_constant);
  EXPECT_EQ(padding.bit_offset, 3u);
  const ReportField& xy = d.fields[2];
  EXPECT_EQ(xy.bit_offset, 8u);
  EXPECT_TRUE(xy.is_relative);
  EXPECT_EQ(xy.logical_minimum, -127);
  EXPECT_EQ(xy.logical_maximum, 127);
  EXPECT_EQ(xy.variable_usage(0), extended_usage(1, 0x30));
  EXPECT_EQ(xy.variable_usage(1), extended_usage(1, 0x31));
  ASSERT_EQ(d.reports.size(), 1u);
  EXPECT_EQ(d.reports[0].bit_length, 24u);
  ASSERT_EQ(d.collections.size(), 2u);
  EXPECT_EQ(d.collections[1].parent, 0u);
  EXPECT_EQ(d.collections[0].usage, extended_usage(1, 2));
  EXPECT_EQ(xy.collection, 1u);
}

TEST(ReportDescriptor, LongItemsAreSkipped) {
  Bytes with_long = kMouse;
  const Bytes long_item = {0xFE, 0x03, 0x42,
                           0x81, 0x02, 0xC0};  // data that would mean something if read
  with_long.insert(with_long.begin() + 6, long_item.begin(), long_item.end());
  const ReportDescriptor d = parse(with_long);
  EXPECT_EQ(d.fields.size(), 3u);
  EXPECT_EQ(d.reports[0].bit_length, 24u);
}

TEST(ReportDescriptor, ReportIdsSeparateLayouts) {
  const Bytes bytes = {0x05, 0x01, 0x09, 0x00, 0xA1, 0x01, 0x85, 0x01, 0x09, 0x30,
                       0x75, 0x10, 0x95, 0x01, 0x81, 0x02,                          // ID 1: 16 bits
                       0x85, 0x02, 0x09, 0x31, 0x75, 0x04, 0x95, 0x03, 0x81, 0x02,  // ID 2: 12 bits
                       0x09, 0x32, 0x91, 0x02,                                      // ID 2 output
                       0xC0};
  const ReportDescriptor d = parse(bytes);
  EXPECT_TRUE(d.uses_report_ids);
  ASSERT_NE(d.find_report(ReportKind::input, 1), nullptr);
  EXPECT_EQ(d.find_report(ReportKind::input, 1)->bit_length, 16u);
  EXPECT_EQ(d.find_report(ReportKind::input, 2)->bit_length, 12u);
  EXPECT_EQ(d.find_report(ReportKind::output, 2)->bit_length, 12u);
  EXPECT_EQ(d.find_report(ReportKind::input, 3), nullptr);
  EXPECT_EQ(d.fields[1].bit_offset, 0u);  // offsets restart per report
}

TEST(ReportDescriptor, MaximumIsUnsignedUnlessMinimumIsNegative) {
  const Bytes bytes = {0x15, 0x00, 0x25, 0xFF, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02,  // 0..255
                       0x15, 0xFF, 0x25, 0xFF, 0x81, 0x02,                          // -1..-1
                       0x15, 0x00, 0x27, 0xFF, 0xFF, 0xFF, 0xFF, 0x75, 0x20, 0x81,
                       0x02};  // 0..4294967295
  const ReportDescriptor d = parse(bytes);
  EXPECT_EQ(d.fields[0].logical_maximum, 255);
  EXPECT_EQ(d.fields[1].logical_minimum, -1);
  EXPECT_EQ(d.fields[1].logical_maximum, -1);
  EXPECT_EQ(d.fields[2].logical_maximum, 4294967295LL);
}

TEST(ReportDescriptor, UsageRangesAndExtendedUsages) {
  const Bytes bytes = {0x05, 0x09, 0x19, 0x01, 0x29, 0x04,  // Button 1..4
                       0x0B, 0x38, 0x02, 0x0C, 0x00,  // extended: Consumer AC Pan (0x000C0238)
                       0x09, 0x07,                    // Button 7 (page still Button)
                       0x75, 0x01, 0x95, 0x08, 0x25, 0x01, 0x81, 0x02};
  const ReportDescriptor d = parse(bytes);
  const ReportField& field = d.fields.at(0);
  EXPECT_EQ(field.usage_count(), 6u);
  EXPECT_EQ(field.variable_usage(3), extended_usage(9, 4));
  EXPECT_EQ(field.variable_usage(4), extended_usage(0x0C, 0x238));
  EXPECT_EQ(field.variable_usage(5), extended_usage(9, 7));
  EXPECT_EQ(field.variable_usage(7), extended_usage(9, 7));  // the last usage repeats
  EXPECT_EQ(field.usage_at(6), std::nullopt);
}

TEST(ReportDescriptor, LocalItemsApplyToOneMainItemOnly) {
  const Bytes bytes = {0x05, 0x01, 0x09, 0x30, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0x81, 0x02};
  const ReportDescriptor d = parse(bytes);
  EXPECT_EQ(d.fields[0].usages.size(), 1u);
  EXPECT_TRUE(d.fields[1].usages.empty());
}

TEST(ReportDescriptor, PushAndPopRestoreGlobals) {
  const Bytes bytes = {0x05, 0x01, 0x75, 0x08, 0x95, 0x01, 0x15, 0x00, 0x25, 0x10,
                       0xA4,  // Push
                       0x05, 0x09, 0x75, 0x10, 0x25, 0x7F, 0x09, 0x01, 0x81, 0x02,
                       0xB4,  // Pop
                       0x09, 0x30, 0x81, 0x02};
  const ReportDescriptor d = parse(bytes);
  EXPECT_EQ(d.fields[0].bit_size, 16u);
  EXPECT_EQ(d.fields[1].bit_size, 8u);
  EXPECT_EQ(d.fields[1].logical_maximum, 16);
  EXPECT_EQ(d.fields[1].variable_usage(0), extended_usage(1, 0x30));
}

TEST(ReportDescriptor, ArrayRelativeAndNullStateFlags) {
  const Bytes bytes = {0x75, 0x08, 0x95, 0x01, 0x81, 0x00,  // Data, Array, Absolute
                       0x81, 0x46};                         // Data, Variable, Relative, Null State
  const ReportDescriptor d = parse(bytes);
  EXPECT_FALSE(d.fields[0].is_variable);
  EXPECT_FALSE(d.fields[0].is_relative);
  EXPECT_FALSE(d.fields[0].has_null_state);
  EXPECT_TRUE(d.fields[1].is_variable);
  EXPECT_TRUE(d.fields[1].is_relative);
  EXPECT_TRUE(d.fields[1].has_null_state);
}

TEST(ReportDescriptor, PhysicalUnitAndExponent) {
  const Bytes bytes = {
      0x15, 0x00, 0x26, 0xFF, 0x7F, 0x75, 0x10, 0x95, 0x01,
      0x81, 0x02,                                            // no physical: same as logical
      0x35, 0x00, 0x46, 0x00, 0x08, 0x65, 0x13, 0x55, 0x0D,  // 0..2048 inch, exponent nibble -3
      0x81, 0x02, 0x55, 0xFD,                                // exponent written as a byte: -3
      0x81, 0x02, 0x55, 0x02, 0x81, 0x02};
  const ReportDescriptor d = parse(bytes);
  EXPECT_EQ(d.fields[0].physical_minimum, 0);
  EXPECT_EQ(d.fields[0].physical_maximum, 32767);
  EXPECT_EQ(d.fields[1].physical_maximum, 2048);
  EXPECT_EQ(d.fields[1].unit, 0x13u);
  EXPECT_EQ(d.fields[1].unit_exponent, -3);
  EXPECT_EQ(d.fields[2].unit_exponent, -3);
  EXPECT_EQ(d.fields[3].unit_exponent, 2);
}

// A wheel and its Resolution Multiplier in one logical collection, a second wheel in
// another: only the first is scaled. Digitizer 0x48 (Width) is not a multiplier.
// One descriptor item, or one collection, a line:
// clang-format off
const Bytes kWheels = {
    0x05, 0x01, 0x09, 0x02, 0xA1, 0x01,
    0xA1, 0x02,                                                  // Collection (Logical)
    0x09, 0x48, 0x15, 0x00, 0x25, 0x01, 0x35, 0x01, 0x45, 0x78,  //   Resolution Multiplier: physical 1..120
    0x75, 0x02, 0x95, 0x01, 0xB1, 0x02,                          //   Feature (Variable)
    0x35, 0x00, 0x45, 0x00,
    0x09, 0x38, 0x15, 0x81, 0x25, 0x7F, 0x75, 0x08, 0x81, 0x06,  //   Wheel, relative
    0xC0,
    0xA1, 0x02,                                                  // Collection (Logical)
    0x05, 0x0D, 0x09, 0x48, 0x15, 0x00, 0x25, 0x01, 0x35, 0x01, 0x45, 0x10,
    0x75, 0x02, 0xB1, 0x02,                                      //   Digitizer Width feature
    0x35, 0x00, 0x45, 0x00,
    0x05, 0x01, 0x09, 0x38, 0x15, 0x81, 0x25, 0x7F, 0x75, 0x08, 0x81, 0x06,
    0xC0, 0xC0};
// clang-format on

TEST(ReportDescriptor, ResolutionMultiplierAppliesToItsLogicalCollection) {
  const ReportDescriptor d = parse(kWheels);
  std::vector<double> wheel_multipliers;
  for (const ReportField& field : d.fields) {
    if (field.kind == ReportKind::input) wheel_multipliers.push_back(field.resolution_multiplier);
  }
  EXPECT_EQ(wheel_multipliers, (std::vector<double>{120.0, 1.0}));
}

TEST(ReportDescriptor, MalformedDescriptorsAreClearErrors) {
  EXPECT_EQ(error_of({0x05}), "byte 0: item 0x05 truncated: needs 1 more bytes, descriptor has 0");
  EXPECT_EQ(error_of({0x09, 0x01, 0x27, 0x01, 0x02}),
            "byte 2: item 0x27 truncated: needs 4 more bytes, descriptor has 2");
  EXPECT_EQ(error_of({0xFE, 0x10, 0x01, 0x00}),
            "byte 0: item 0xfe truncated: needs 18 more bytes, descriptor has 3");
  EXPECT_EQ(error_of({0xB4}), "byte 0: Pop: without a matching Push");
  EXPECT_EQ(error_of({0x95, 0x01, 0x81, 0x02}), "byte 2: Input: report size 0 is not 1..32");
  EXPECT_EQ(error_of({0x75, 0x21, 0x95, 0x01, 0x81, 0x02}),
            "byte 4: Input: report size 33 is not 1..32");
  EXPECT_EQ(error_of({0x75, 0x20, 0x97, 0xFF, 0xFF, 0xFF, 0xFF, 0x81, 0x02}),
            "byte 7: Input: report count 4294967295 makes report 0 longer than 16384 bytes");
  EXPECT_EQ(error_of({0xC0}), "byte 0: End Collection: without an open Collection");
  EXPECT_EQ(error_of({0xA1, 0x01}), "byte 2: end of descriptor with 1 collection(s) still open");
  EXPECT_EQ(error_of({0x85, 0x00}), "byte 0: Report ID: 0 is not 1..255");
  EXPECT_EQ(error_of({0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0x85, 0x01}),
            "byte 6: Report ID: first Report ID comes after main items that had none");
  EXPECT_EQ(error_of({0x29, 0x05}), "byte 0: Usage Maximum: without a preceding Usage Minimum");
  EXPECT_EQ(error_of({0x19, 0x05, 0x29, 0x01}),
            "byte 2: Usage Maximum: maximum is below the minimum");
  EXPECT_EQ(error_of({0x19, 0x05, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02}),
            "byte 6: Input: Usage Minimum without a Usage Maximum");
  EXPECT_EQ(error_of({0xA9, 0x00}), "byte 0: Delimiter: close without open");
}

TEST(ReportDescriptor, NestingIsBounded) {
  DescriptorLimits limits;
  limits.max_collection_depth = 4;
  limits.max_push_depth = 2;
  EXPECT_EQ(error_of(Bytes(5 * 2, 0xA1), limits),
            "byte 8: Collection: nested deeper than 4");  // the fifth
  EXPECT_EQ(error_of({0xA4, 0xA4, 0xA4}, limits), "byte 2: Push: nested deeper than 2");
  // The default limits hold against a descriptor of nothing but Collection items.
  EXPECT_NE(error_of(Bytes(20000, 0xA0)).find("nested deeper than 32"), std::string::npos);
}

TEST(ReportDescriptor, DelimiterKeepsOnlyTheFirstUsageSet) {
  const Bytes bytes = {0x05, 0x01, 0xA9, 0x01, 0x09, 0x30, 0xA9, 0x00, 0xA9, 0x01,
                       0x09, 0x31, 0xA9, 0x00, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02};
  const ReportDescriptor d = parse(bytes);
  const ReportField& field = d.fields.at(0);
  EXPECT_EQ(field.usages,
            (std::vector<UsageRange>{{extended_usage(1, 0x30), extended_usage(1, 0x30)}}));
}

// Random and mutated descriptors: a result or a DescriptorError, never anything else.
TEST(ReportDescriptor, ArbitraryBytesNeverCrash) {
  std::mt19937 random(7);
  std::size_t parsed = 0;
  std::size_t rejected = 0;
  auto attempt = [&](const Bytes& bytes) {
    try {
      parse(bytes);
      ++parsed;
    } catch (const DescriptorError&) {
      ++rejected;
    }
  };
  for (int trial = 0; trial < 20000; ++trial) {
    Bytes bytes(random() % 64);
    for (auto& byte : bytes) byte = static_cast<std::uint8_t>(random());
    attempt(bytes);
  }
  for (const Bytes& base : {kMouse, kWheels}) {
    for (std::size_t cut = 0; cut < base.size(); ++cut)
      attempt(Bytes(base.begin(), base.begin() + cut));
    for (std::size_t i = 0; i < base.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        Bytes mutated = base;
        mutated[i] ^= static_cast<std::uint8_t>(1 << bit);
        attempt(mutated);
      }
    }
  }
  EXPECT_GT(parsed, 0u);
  EXPECT_GT(rejected, 0u);
}

}  // namespace
}  // namespace hatchlight::hid
