#include "osc/osc_datagram.h"

#include <cstddef>
#include <cstring>
#include <memory>
#include <string_view>

#include <fmt/format.h>
#include <lo/lo_lowlevel.h>

namespace hatchlight::osc {

namespace {

using control::Error;

struct MessageFree {
  void operator()(lo_message message) const { lo_message_free(message); }
};
using MessagePtr = std::unique_ptr<std::remove_pointer_t<lo_message>, MessageFree>;

// liblo's argv points 4-byte aligned into its copy of the message (OSC pads to 4), while lo_arg
// holds 8-byte members: reading one through an lo_arg is a misaligned access (UBSan says so on
// any message with an odd number of words before it). So each value is copied out as bytes.
template <class T>
T read_value(const std::byte* at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  return value;
}

control::Result<OscArgument> argument(char type, const std::byte* value, std::size_t index) {
  switch (type) {
    case LO_INT32:
      return OscArgument{read_value<std::int32_t>(value)};
    case LO_INT64:
      return OscArgument{read_value<std::int64_t>(value)};
    case LO_FLOAT:
      return OscArgument{read_value<float>(value)};
    case LO_DOUBLE:
      return OscArgument{read_value<double>(value)};
    case LO_STRING:
    case LO_SYMBOL:
      return OscArgument{std::string(reinterpret_cast<const char*>(value))};
    case LO_TRUE:
      return OscArgument{true};
    case LO_FALSE:
      return OscArgument{false};
    default:
      return Error{fmt::format("argument {}", index + 1),
                   fmt::format("OSC type '{}' carries no control value (expected i, h, f, d, s, "
                               "T or F)",
                               std::string_view(&type, 1))};
  }
}

}  // namespace

control::Result<OscMessage> decode_datagram(std::span<const std::uint8_t> bytes) {
  if (bytes.size() > kMaxOscDatagramBytes) {
    return Error{"datagram", fmt::format("{} bytes; at most {} for an OSC message", bytes.size(),
                                         kMaxOscDatagramBytes)};
  }
  constexpr std::string_view kBundle = "#bundle";
  if (bytes.size() >= kBundle.size() &&
      std::memcmp(bytes.data(), kBundle.data(), kBundle.size()) == 0) {
    return Error{"datagram", "an OSC bundle; send each message on its own"};
  }
  // liblo copies the bytes before it swaps them, but takes a non-const pointer.
  std::vector<std::uint8_t> copy(bytes.begin(), bytes.end());
  int result = 0;
  const MessagePtr message(lo_message_deserialise(copy.data(), copy.size(), &result));
  if (!message) {
    return Error{"datagram", fmt::format("not an OSC 1.0 message (liblo error {})", result)};
  }
  // The address is the datagram's first string, which lo_message_deserialise checked is
  // terminated and padded inside it.
  OscMessage decoded{.address = reinterpret_cast<const char*>(copy.data())};
  const char* types = lo_message_get_types(message.get());
  lo_arg** values = lo_message_get_argv(message.get());
  const int count = lo_message_get_argc(message.get());
  for (int i = 0; i < count; ++i) {
    const auto index = static_cast<std::size_t>(i);
    control::Result<OscArgument> next =
        argument(types[i], reinterpret_cast<const std::byte*>(values[i]), index);
    if (!next) return next.error();
    decoded.arguments.push_back(std::move(next).value());
  }
  return decoded;
}

std::vector<std::uint8_t> encode_datagram(const OscMessage& message) {
  const MessagePtr out(lo_message_new());
  for (const OscArgument& value : message.arguments) {
    struct Add {
      lo_message m;
      void operator()(std::int32_t v) const { lo_message_add_int32(m, v); }
      void operator()(std::int64_t v) const { lo_message_add_int64(m, v); }
      void operator()(float v) const { lo_message_add_float(m, v); }
      void operator()(double v) const { lo_message_add_double(m, v); }
      void operator()(const std::string& v) const { lo_message_add_string(m, v.c_str()); }
      void operator()(bool v) const { v ? lo_message_add_true(m) : lo_message_add_false(m); }
    };
    std::visit(Add{out.get()}, value);
  }
  std::vector<std::uint8_t> bytes(lo_message_length(out.get(), message.address.c_str()));
  lo_message_serialise(out.get(), message.address.c_str(), bytes.data(), nullptr);
  return bytes;
}

}  // namespace hatchlight::osc
