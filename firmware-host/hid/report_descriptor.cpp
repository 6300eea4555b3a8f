#include "hid/report_descriptor.h"

#include <algorithm>
#include <string>

#include "hid/descriptor_item_reader.h"

namespace hatchlight::hid {

namespace {

namespace main_tag {
constexpr std::uint8_t input = 0x8, output = 0x9, collection = 0xA, feature = 0xB,
                       end_collection = 0xC;
}
namespace global_tag {
constexpr std::uint8_t usage_page = 0x0, logical_minimum = 0x1, logical_maximum = 0x2,
                       physical_minimum = 0x3, physical_maximum = 0x4, unit_exponent = 0x5,
                       unit = 0x6, report_size = 0x7, report_id = 0x8, report_count = 0x9,
                       push = 0xA, pop = 0xB;
}
namespace local_tag {
constexpr std::uint8_t usage = 0x0, usage_minimum = 0x1, usage_maximum = 0x2, delimiter = 0xA;
}

const char* item_name(const DescriptorItem& item) {
  static constexpr const char* kMain[16] = {
      "main item 0x0",  "main item 0x1", "main item 0x2", "main item 0x3",
      "main item 0x4",  "main item 0x5", "main item 0x6", "main item 0x7",
      "Input",          "Output",        "Collection",    "Feature",
      "End Collection", "main item 0xD", "main item 0xE", "main item 0xF"};
  static constexpr const char* kGlobal[16] = {"Usage Page",
                                              "Logical Minimum",
                                              "Logical Maximum",
                                              "Physical Minimum",
                                              "Physical Maximum",
                                              "Unit Exponent",
                                              "Unit",
                                              "Report Size",
                                              "Report ID",
                                              "Report Count",
                                              "Push",
                                              "Pop",
                                              "global item 0xC",
                                              "global item 0xD",
                                              "global item 0xE",
                                              "global item 0xF"};
  static constexpr const char* kLocal[16] = {"Usage",
                                             "Usage Minimum",
                                             "Usage Maximum",
                                             "Designator Index",
                                             "Designator Minimum",
                                             "Designator Maximum",
                                             "local item 0x6",
                                             "String Index",
                                             "String Minimum",
                                             "String Maximum",
                                             "Delimiter",
                                             "local item 0xB",
                                             "local item 0xC",
                                             "local item 0xD",
                                             "local item 0xE",
                                             "local item 0xF"};
  switch (item.type) {
    case ItemType::main:
      return kMain[item.tag];
    case ItemType::global:
      return kGlobal[item.tag];
    case ItemType::local:
      return kLocal[item.tag];
    case ItemType::reserved:
      return "reserved item";
    case ItemType::long_item:
      return "long item";
  }
  return "item";
}

struct GlobalState {
  std::uint16_t usage_page = 0;
  std::int64_t logical_minimum = 0;
  std::int64_t logical_maximum = 0;
  std::int64_t physical_minimum = 0;
  std::int64_t physical_maximum = 0;
  std::int32_t unit_exponent = 0;
  std::uint32_t unit = 0;
  std::uint32_t report_size = 0;
  std::uint8_t report_id = 0;
  std::uint32_t report_count = 0;
};

struct LocalState {
  std::vector<UsageRange> usages;
  std::optional<ExtendedUsage> usage_minimum;
  bool in_delimiter = false;
  int delimiter_sets = 0;  // alternative usage sets seen; only the first is kept
};

// A maximum read as signed would turn the common `Logical Maximum (255)` coded in one
// byte into -1; like the Linux HID core, read it unsigned unless the minimum is negative.
std::int64_t maximum_value(const DescriptorItem& item, std::int64_t minimum) {
  return minimum < 0 ? item.signed_data() : static_cast<std::int64_t>(item.data);
}

// Unit Exponent is a 4-bit two's-complement nibble (HID 6.2.2.7); some descriptors
// write it as a full signed byte instead, which a value above 0xF reveals.
std::int32_t unit_exponent_value(const DescriptorItem& item) {
  if (item.data <= 0xF)
    return item.data >= 8 ? static_cast<std::int32_t>(item.data) - 16 : item.data;
  return item.signed_data();
}

class DescriptorParser {
 public:
  explicit DescriptorParser(const DescriptorLimits& limits) : limits_(limits) {}

  void take(const DescriptorItem& item) {
    switch (item.type) {
      case ItemType::main:
        take_main(item);
        break;
      case ItemType::global:
        take_global(item);
        break;
      case ItemType::local:
        take_local(item);
        break;
      case ItemType::reserved:  // no meaning defined: skipped like the Linux HID core does
      case ItemType::long_item:
        break;
    }
  }

  ReportDescriptor finish(std::size_t end_offset) {
    if (!open_collections_.empty()) {
      throw DescriptorError("byte " + std::to_string(end_offset) + ": end of descriptor with " +
                            std::to_string(open_collections_.size()) + " collection(s) still open");
    }
    if (local_.in_delimiter) {
      throw DescriptorError("byte " + std::to_string(end_offset) +
                            ": end of descriptor inside a Delimiter set");
    }
    apply_resolution_multipliers();
    return std::move(descriptor_);
  }

 private:
  [[noreturn]] void fail(const DescriptorItem& item, const std::string& what) const {
    throw DescriptorError("byte " + std::to_string(item.offset) + ": " + item_name(item) + ": " +
                          what);
  }

  void take_global(const DescriptorItem& item) {
    switch (item.tag) {
      case global_tag::usage_page:
        if (item.data > 0xFFFF)
          fail(item, "page " + std::to_string(item.data) + " exceeds 16 bits");
        global_.usage_page = static_cast<std::uint16_t>(item.data);
        break;
      case global_tag::logical_minimum:
        global_.logical_minimum = item.signed_data();
        break;
      case global_tag::logical_maximum:
        global_.logical_maximum = maximum_value(item, global_.logical_minimum);
        break;
      case global_tag::physical_minimum:
        global_.physical_minimum = item.signed_data();
        break;
      case global_tag::physical_maximum:
        global_.physical_maximum = maximum_value(item, global_.physical_minimum);
        break;
      case global_tag::unit_exponent:
        global_.unit_exponent = unit_exponent_value(item);
        break;
      case global_tag::unit:
        global_.unit = item.data;
        break;
      case global_tag::report_size:
        global_.report_size = item.data;
        break;
      case global_tag::report_count:
        global_.report_count = item.data;
        break;
      case global_tag::report_id:
        if (item.data == 0 || item.data > 0xFF)
          fail(item, std::to_string(item.data) + " is not 1..255");
        if (!descriptor_.uses_report_ids && !descriptor_.fields.empty()) {
          fail(item, "first Report ID comes after main items that had none");
        }
        descriptor_.uses_report_ids = true;
        global_.report_id = static_cast<std::uint8_t>(item.data);
        break;
      case global_tag::push:
        if (global_stack_.size() >= limits_.max_push_depth) {
          fail(item, "nested deeper than " + std::to_string(limits_.max_push_depth));
        }
        global_stack_.push_back(global_);
        break;
      case global_tag::pop:
        if (global_stack_.empty()) fail(item, "without a matching Push");
        global_ = global_stack_.back();
        global_stack_.pop_back();
        break;
      default:
        break;  // reserved global tags carry nothing we use
    }
  }

  ExtendedUsage usage_value(const DescriptorItem& item) const {
    // A 4-byte usage carries its own page; shorter ones take the current Usage Page.
    return item.data_size == 4
               ? item.data
               : extended_usage(global_.usage_page, static_cast<std::uint16_t>(item.data));
  }

  void take_local(const DescriptorItem& item) {
    if (item.tag == local_tag::delimiter) {
      if (item.data == 1) {
        if (local_.in_delimiter) fail(item, "nested Delimiter sets");
        local_.in_delimiter = true;
        ++local_.delimiter_sets;
      } else if (item.data == 0) {
        if (!local_.in_delimiter) fail(item, "close without open");
        local_.in_delimiter = false;
      } else {
        fail(item, "value " + std::to_string(item.data) + " is neither 1 (open) nor 0 (close)");
      }
      return;
    }
    const bool alternative_set = local_.in_delimiter && local_.delimiter_sets > 1;
    switch (item.tag) {
      case local_tag::usage:
        if (!alternative_set) local_.usages.push_back({usage_value(item), usage_value(item)});
        break;
      case local_tag::usage_minimum:
        local_.usage_minimum = usage_value(item);
        break;
      case local_tag::usage_maximum: {
        if (!local_.usage_minimum) fail(item, "without a preceding Usage Minimum");
        const ExtendedUsage first = *local_.usage_minimum;
        const ExtendedUsage last = usage_value(item);
        if (usage_page_of(first) != usage_page_of(last)) fail(item, "range spans two usage pages");
        if (last < first) fail(item, "maximum is below the minimum");
        if (!alternative_set) local_.usages.push_back({first, last});
        local_.usage_minimum.reset();
        break;
      }
      default:
        break;  // designators and strings name things; decoding does not need them
    }
  }

  void take_main(const DescriptorItem& item) {
    switch (item.tag) {
      case main_tag::input:
        add_field(item, ReportKind::input);
        break;
      case main_tag::output:
        add_field(item, ReportKind::output);
        break;
      case main_tag::feature:
        add_field(item, ReportKind::feature);
        break;
      case main_tag::collection: {
        if (open_collections_.size() >= limits_.max_collection_depth) {
          fail(item, "nested deeper than " + std::to_string(limits_.max_collection_depth));
        }
        if (item.data > 0xFF) fail(item, "type " + std::to_string(item.data) + " exceeds one byte");
        Collection collection;
        collection.type = static_cast<std::uint8_t>(item.data);
        collection.usage = local_.usages.empty() ? 0 : local_.usages.front().first;
        if (!open_collections_.empty()) collection.parent = open_collections_.back();
        open_collections_.push_back(descriptor_.collections.size());
        descriptor_.collections.push_back(collection);
        break;
      }
      case main_tag::end_collection:
        if (open_collections_.empty()) fail(item, "without an open Collection");
        open_collections_.pop_back();
        break;
      default:
        break;  // reserved main tags: skipped like the Linux HID core does
    }
    local_ = LocalState{};  // local items apply to the next main item only
  }

  ReportLayout& layout_for(ReportKind kind, std::uint8_t report_id) {
    for (ReportLayout& layout : descriptor_.reports) {
      if (layout.kind == kind && layout.report_id == report_id) return layout;
    }
    descriptor_.reports.push_back({kind, report_id, 0});
    return descriptor_.reports.back();
  }

  void add_field(const DescriptorItem& item, ReportKind kind) {
    if (local_.usage_minimum) fail(item, "Usage Minimum without a Usage Maximum");
    if (global_.report_count == 0) return;  // declares no bits
    if (global_.report_size == 0 || global_.report_size > 32) {
      fail(item, "report size " + std::to_string(global_.report_size) + " is not 1..32");
    }
    ReportLayout& layout = layout_for(kind, global_.report_id);
    const std::uint64_t end_bit =
        layout.bit_length + static_cast<std::uint64_t>(global_.report_size) * global_.report_count;
    if (end_bit > static_cast<std::uint64_t>(limits_.max_report_bytes) * 8) {
      fail(item, "report count " + std::to_string(global_.report_count) + " makes report " +
                     std::to_string(global_.report_id) + " longer than " +
                     std::to_string(limits_.max_report_bytes) + " bytes");
    }
    ReportField field;
    field.kind = kind;
    field.report_id = global_.report_id;
    field.bit_offset = layout.bit_length;
    field.bit_size = global_.report_size;
    field.count = global_.report_count;
    field.is_constant = (item.data & 0x01) != 0;
    field.is_variable = (item.data & 0x02) != 0;
    field.is_relative = (item.data & 0x04) != 0;
    field.has_null_state = (item.data & 0x40) != 0;
    field.logical_minimum = global_.logical_minimum;
    field.logical_maximum = global_.logical_maximum;
    // Both physical extents 0 means "same as logical" (HID 6.2.2.7).
    const bool physical_declared = global_.physical_minimum != 0 || global_.physical_maximum != 0;
    field.physical_minimum = physical_declared ? global_.physical_minimum : global_.logical_minimum;
    field.physical_maximum = physical_declared ? global_.physical_maximum : global_.logical_maximum;
    field.unit = global_.unit;
    field.unit_exponent = global_.unit_exponent;
    field.usages = local_.usages;
    if (!open_collections_.empty()) field.collection = open_collections_.back();
    layout.bit_length = static_cast<std::uint32_t>(end_bit);
    descriptor_.fields.push_back(std::move(field));
  }

  bool is_within(std::optional<std::size_t> collection, std::size_t ancestor) const {
    for (auto c = collection; c; c = descriptor_.collections[*c].parent) {
      if (*c == ancestor) return true;
    }
    return false;
  }

  // HUT 1.12, 4.3.1: a Resolution Multiplier applies to every control of its logical
  // collection (the nearest logical ancestor), or of the whole report if it has none.
  void apply_resolution_multipliers() {
    for (const ReportField& multiplier : descriptor_.fields) {
      if (multiplier.is_constant || !multiplier.is_variable ||
          multiplier.variable_usage(0) != kResolutionMultiplier) {
        continue;
      }
      // Linux sets the multiplier to its logical maximum; its physical value is the multiplier.
      const std::int64_t logical_range = multiplier.logical_maximum - multiplier.logical_minimum;
      const double effective =
          logical_range == 0 ? 1.0 : static_cast<double>(multiplier.physical_maximum);
      const double value =
          effective > 0 ? effective : 1.0;  // a zero multiplier would divide by zero
      std::optional<std::size_t> scope = multiplier.collection;
      while (scope && descriptor_.collections[*scope].type != kLogicalCollection &&
             descriptor_.collections[*scope].parent) {
        scope = descriptor_.collections[*scope].parent;
      }
      for (ReportField& control : descriptor_.fields) {
        if (control.kind != ReportKind::input) continue;
        if (scope ? is_within(control.collection, *scope)
                  : control.report_id == multiplier.report_id) {
          control.resolution_multiplier = value;
        }
      }
    }
  }

  DescriptorLimits limits_;
  ReportDescriptor descriptor_;
  GlobalState global_;
  std::vector<GlobalState> global_stack_;
  LocalState local_;
  std::vector<std::size_t> open_collections_;
};

}  // namespace

std::uint64_t ReportField::usage_count() const {
  std::uint64_t total = 0;
  for (const UsageRange& range : usages)
    total += static_cast<std::uint64_t>(range.last - range.first) + 1;
  return total;
}

std::optional<ExtendedUsage> ReportField::usage_at(std::uint64_t index) const {
  for (const UsageRange& range : usages) {
    const std::uint64_t size = static_cast<std::uint64_t>(range.last - range.first) + 1;
    if (index < size) return static_cast<ExtendedUsage>(range.first + index);
    index -= size;
  }
  return std::nullopt;
}

ExtendedUsage ReportField::variable_usage(std::uint32_t element) const {
  if (usages.empty()) return 0;
  return usage_at(element).value_or(usages.back().last);
}

const ReportLayout* ReportDescriptor::find_report(ReportKind kind, std::uint8_t report_id) const {
  const auto found = std::find_if(reports.begin(), reports.end(), [&](const ReportLayout& layout) {
    return layout.kind == kind && layout.report_id == report_id;
  });
  return found == reports.end() ? nullptr : &*found;
}

ReportDescriptor parse_report_descriptor(std::span<const std::uint8_t> bytes,
                                         const DescriptorLimits& limits) {
  DescriptorItemReader reader(bytes);
  DescriptorParser parser(limits);
  while (const auto item = reader.next()) parser.take(*item);
  return parser.finish(bytes.size());
}

}  // namespace hatchlight::hid
