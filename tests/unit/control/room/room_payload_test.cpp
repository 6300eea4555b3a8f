#include "control/room/room_payload.h"

#include <gtest/gtest.h>

namespace hatchlight::control::room {
namespace {

ControlMessage azimuth_message() {
  ControlMessage message;
  message.origin = "dial";
  message.session = 0x00c0ffee12345678ull;
  message.request.seq = 42;
  message.request.t_ns = 123456789;
  message.request.command = Command::Set;
  message.request.assignments = {{"light.azimuth", 35.0}, {"technique", std::string("map")}};
  return message;
}

TEST(ControlPayload, EncodesOriginSessionAndTheSocketsSetRequest) {
  EXPECT_EQ(encode_control_payload(azimuth_message()),
            "origin=dial session=00c0ffee12345678 hatchlight/1 42 123456789 set light.azimuth=35 "
            "technique=map");
}

TEST(ControlPayload, RoundTrips) {
  Result<ControlMessage> parsed = parse_control_payload(encode_control_payload(azimuth_message()));
  ASSERT_TRUE(parsed) << parsed.error().field << ": " << parsed.error().message;
  EXPECT_EQ(parsed.value(), azimuth_message());
}

// The same rejection, field and message as on the control socket.
TEST(ControlPayload, RejectsWhatTheSocketRejectsWithTheSameField) {
  const std::string head = "origin=dial session=0000000000000001 ";
  for (const char* body :
       {"hatchlight/1 1 0 set light.elevation=500", "hatchlight/1 1 0 set light.azimuth=nan",
        "hatchlight/1 1 0 set no.such.key=1", "hatchlight/1 1 0 set technique=laser",
        "hatchlight/1 1 0 set light.azimuth=1 light.azimuth=2",
        "hatchlight/2 1 0 set light.azimuth=1", "hatchlight/1 x 0 set light.azimuth=1"}) {
    Result<Request, RequestError> socket = parse_request(body);
    ASSERT_FALSE(socket) << body;
    Result<ControlMessage> network = parse_control_payload(head + body);
    ASSERT_FALSE(network) << body;
    EXPECT_EQ(network.error(), socket.error().error) << body;
  }
}

TEST(ControlPayload, RejectsOtherCommandsBadHeadersGarbageAndOversizedPayloads) {
  auto field_of = [](std::string_view payload) {
    Result<ControlMessage> parsed = parse_control_payload(payload);
    return parsed ? std::string("accepted") : parsed.error().field;
  };
  EXPECT_EQ(field_of("origin=dial session=0000000000000001 hatchlight/1 1 0 get light.azimuth"),
            "command");
  EXPECT_EQ(field_of("origin=dial session=0000000000000001 hatchlight/1 1 0 status"), "command");
  EXPECT_EQ(field_of("hatchlight/1 1 0 set light.azimuth=1"), "origin");
  EXPECT_EQ(field_of("origin=a/b session=0000000000000001 hatchlight/1 1 0 set light.azimuth=1"),
            "origin");
  EXPECT_EQ(field_of("origin=dial hatchlight/1 1 0 set light.azimuth=1"), "session");
  EXPECT_EQ(field_of("origin=dial session=12 hatchlight/1 1 0 set light.azimuth=1"), "session");
  EXPECT_EQ(field_of("origin=dial session=000000000000000g hatchlight/1 1 0 set light.azimuth=1"),
            "session");
  EXPECT_EQ(field_of(""), "origin");
  EXPECT_EQ(field_of(std::string("\x00\xff\x13garbage", 10)), "payload");
  EXPECT_EQ(field_of("origin=dial session=0000000000000001 hatchlight/1 1 0 set light.azimuth=1\n"),
            "payload");
  std::string oversized =
      "origin=dial session=0000000000000001 hatchlight/1 1 0 set light.azimuth=1";
  oversized += std::string(kMaxControlPayloadBytes, ' ');
  EXPECT_EQ(field_of(oversized), "payload");
}

TEST(ControlPayload, CarriesASceneNameButNeverAPath) {
  ControlMessage message = azimuth_message();
  message.request.scene = "hard/thin_caster";
  const std::string payload = encode_control_payload(message);
  EXPECT_NE(payload.find(" set scene=hard/thin_caster light.azimuth=35"), std::string::npos);
  Result<ControlMessage> parsed = parse_control_payload(payload);
  ASSERT_TRUE(parsed) << parsed.error().field << ": " << parsed.error().message;
  EXPECT_EQ(parsed.value(), message);
  for (const char* path : {"/etc/hatchlight/x.toml", "./x", "x.toml", "../config/x"}) {
    message.request.scene = path;
    Result<ControlMessage> refused = parse_control_payload(encode_control_payload(message));
    ASSERT_FALSE(refused) << path;
    EXPECT_EQ(refused.error().field, "scene");
    // The socket takes the same request: a path is refused for the room only.
    EXPECT_TRUE(parse_request(encode_request(message.request))) << path;
  }
}

TEST(ControlPayload, SessionsDiffer) {
  EXPECT_NE(random_session(), random_session());  // 2^-64 to fail by chance
}

TEST(StatusPayload, RoundTripsAndSanitisesTokens) {
  KioskStatus status{true, {{"fps", "30"}, {"technique", "pcf"}, {"scene", "my scene"}}};
  const std::string payload = encode_status_payload(status);
  EXPECT_EQ(payload, "state=online fps=30 technique=pcf scene=my_scene");
  Result<KioskStatus> parsed = parse_status_payload(payload);
  ASSERT_TRUE(parsed);
  EXPECT_TRUE(parsed.value().online);
  ASSERT_EQ(parsed.value().fields.size(), 3u);
  EXPECT_EQ(parsed.value().fields[2].value, "my_scene");
  EXPECT_EQ(encode_status_payload({false, {}}), "state=offline");
  EXPECT_FALSE(parse_status_payload("state=online").value().fields.size());
}

TEST(StatusPayload, RejectsPayloadsWithoutState) {
  EXPECT_FALSE(parse_status_payload(""));
  EXPECT_FALSE(parse_status_payload("fps=30 state=online"));
  EXPECT_FALSE(parse_status_payload("state=maybe"));
  EXPECT_FALSE(parse_status_payload("state=online fps"));
  EXPECT_FALSE(parse_status_payload("state=online \x01"));
}

}  // namespace
}  // namespace hatchlight::control::room
