// OSC datagrams through liblo: what a sender's bytes decode to, and what is refused undecoded.
#include <gtest/gtest.h>

#include <lo/lo.h>

#include "osc/osc_datagram.h"

namespace hatchlight::osc {
namespace {

// The bytes liblo's own client would put on the wire.
std::vector<std::uint8_t> wire(const char* path, lo_message message) {
  std::vector<std::uint8_t> bytes(lo_message_length(message, path));
  lo_message_serialise(message, path, bytes.data(), nullptr);
  lo_message_free(message);
  return bytes;
}

TEST(OscDatagram, DecodesEveryTypeAValueComesFrom) {
  lo_message message = lo_message_new();
  lo_message_add_int32(message, -7);
  lo_message_add_int64(message, 1LL << 40);
  lo_message_add_float(message, 1.5f);
  lo_message_add_double(message, 2.25);
  lo_message_add_string(message, "map");
  lo_message_add_true(message);
  lo_message_add_false(message);
  control::Result<OscMessage> decoded = decode_datagram(wire("/hatchlight/set", message));
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  EXPECT_EQ(decoded.value(), (OscMessage{"/hatchlight/set",
                                         {std::int32_t{-7}, std::int64_t{1LL << 40}, 1.5f, 2.25,
                                          std::string("map"), true, false}}));
}

TEST(OscDatagram, EncodeDecodeRoundTrip) {
  const OscMessage reply{"/hatchlight/value", {std::string("light.azimuth"), 35.0f}};
  control::Result<OscMessage> decoded = decode_datagram(encode_datagram(reply));
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(decoded.value(), reply);
}

TEST(OscDatagram, RefusesWhatIsNoMessageOrCarriesNoValue) {
  const std::string garbage = "not osc at all";
  EXPECT_EQ(decode_datagram({reinterpret_cast<const std::uint8_t*>(garbage.data()), garbage.size()})
                .error()
                .field,
            "datagram");
  EXPECT_EQ(decode_datagram({}).error().field, "datagram");
  lo_bundle bundle = lo_bundle_new(LO_TT_IMMEDIATE);
  lo_message inner = lo_message_new();
  lo_message_add_float(inner, 1.0f);
  lo_bundle_add_message(bundle, "/hatchlight/light/azimuth", inner);
  std::vector<std::uint8_t> bundled(lo_bundle_length(bundle));
  lo_bundle_serialise(bundle, bundled.data(), nullptr);
  lo_bundle_free_recursive(bundle);
  EXPECT_EQ(decode_datagram(bundled).error().message,
            "an OSC bundle; send each message on its own");
  lo_message blob_message = lo_message_new();
  const char data[4] = {1, 2, 3, 4};
  lo_blob blob = lo_blob_new(sizeof data, data);
  lo_message_add_blob(blob_message, blob);
  const control::Error blob_error =
      decode_datagram(wire("/hatchlight/light/azimuth", blob_message)).error();
  lo_blob_free(blob);
  EXPECT_EQ(blob_error.field, "argument 1");
  EXPECT_EQ(decode_datagram(std::vector<std::uint8_t>(kMaxOscDatagramBytes + 4, 0)).error().field,
            "datagram");
}

}  // namespace
}  // namespace hatchlight::osc
