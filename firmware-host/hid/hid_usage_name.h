#pragma once
// Names for the HID usages a config file can bind: "dial", "wheel", "x", …, "button.N", or any
// usage as "0xPPPP:0xUUUU" (page:id). Pure.
#include <optional>
#include <string>
#include <string_view>

#include "hid/report_descriptor.h"

namespace hatchlight::hid {

// std::nullopt for a name that is none of the above.
std::optional<ExtendedUsage> parse_usage_name(std::string_view name);
// The config name of `usage` (the named form where there is one), for logs.
std::string usage_name(ExtendedUsage usage);

}  // namespace hatchlight::hid
