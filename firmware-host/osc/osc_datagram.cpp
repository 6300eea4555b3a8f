#include "osc/osc_datagram.h"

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

control::Result<OscArgument> argument(char type, const lo_arg& value, std::size_t index) {
  switch (type) {
    case LO_INT32:
      return OscArgument{std::int32_t{value.i}};
    case LO_INT64:
      return OscArgument{std::int64_t{value.h}};
    case LO_FLOAT:
      return OscArgument{value.f};
    case LO_DOUBLE:
      return OscArgument{value.d};
    case LO_STRING:
    case LO_SYMBOL:
      return OscArgument{std::string(&value.s)};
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
    control::Result<OscArgument> next = argument(types[i], *values[i], index);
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
