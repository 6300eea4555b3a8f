// Accept/reject tables for the hatchlight/1 request and reply grammar, and round trips.
#include <gtest/gtest.h>

#include <string>

#include "control/protocol.h"
#include "control/scene_reference.h"

namespace hatchlight::control {
namespace {

struct Rejected {
  std::string line;
  std::string field;  // the field the error must name
};

class RequestRejected : public testing::TestWithParam<Rejected> {};

TEST_P(RequestRejected, NamesTheOffendingField) {
  Result<Request, RequestError> parsed = parse_request(GetParam().line);
  ASSERT_FALSE(parsed.ok()) << GetParam().line;
  EXPECT_EQ(parsed.error().error.field, GetParam().field) << parsed.error().error.message;
  EXPECT_FALSE(parsed.error().error.message.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Table, RequestRejected,
    testing::Values(
        Rejected{"", "line"}, Rejected{"   ", "line"},
        Rejected{"hatchlight/1 1 0 status\r", "line"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=3\t", "line"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=\x80", "line"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=" + std::string(4100, '1'), "line"},
        Rejected{"hatchlight/2 1 0 status", "version"},
        Rejected{"HATCHLIGHT/1 1 0 status", "version"}, Rejected{"status", "version"},
        Rejected{"hatchlight/1", "seq"}, Rejected{"hatchlight/1 x 0 status", "seq"},
        Rejected{"hatchlight/1 -1 0 status", "seq"}, Rejected{"hatchlight/1 +1 0 status", "seq"},
        Rejected{"hatchlight/1 18446744073709551616 0 status", "seq"},
        Rejected{"hatchlight/1 1", "t_ns"}, Rejected{"hatchlight/1 1 1.5 status", "t_ns"},
        Rejected{"hatchlight/1 1 0", "command"}, Rejected{"hatchlight/1 1 0 SET a=1", "command"},
        Rejected{"hatchlight/1 1 0 reboot", "command"},
        Rejected{"hatchlight/1 1 0 set", "arguments"},
        Rejected{"hatchlight/1 1 0 get", "arguments"},
        Rejected{"hatchlight/1 1 0 status now", "arguments"},
        Rejected{"hatchlight/1 1 0 screenshot out.png", "arguments"},
        Rejected{"hatchlight/1 1 0 set light.azimuth", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.height=3", "light.height"},
        Rejected{"hatchlight/1 1 0 set =3", ""},
        Rejected{"hatchlight/1 1 0 get light.height", "light.height"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=360", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=-0.5", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=nan", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=inf", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.elevation=-inf", "light.elevation"},
        Rejected{"hatchlight/1 1 0 set light.elevation=90.0001", "light.elevation"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=1e999", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=abc", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=0x10", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 set light.distance=0.4", "light.distance"},
        Rejected{"hatchlight/1 1 0 set light.radius=5.5", "light.radius"},
        Rejected{"hatchlight/1 1 0 set shadow.map_size=1024.5", "shadow.map_size"},
        Rejected{"hatchlight/1 1 0 set shadow.map_size=128", "shadow.map_size"},
        Rejected{"hatchlight/1 1 0 set shadow.map_size=8192", "shadow.map_size"},
        Rejected{"hatchlight/1 1 0 set pcf.taps=0", "pcf.taps"},
        Rejected{"hatchlight/1 1 0 set pcf.taps=65", "pcf.taps"},
        Rejected{"hatchlight/1 1 0 set technique=PCF", "technique"},
        Rejected{"hatchlight/1 1 0 set technique=raytrace", "technique"},
        Rejected{"hatchlight/1 1 0 set style=Pencil", "style"},
        Rejected{"hatchlight/1 1 0 set mode=vr", "mode"},
        Rejected{"hatchlight/1 1 0 set outline.enabled=yes", "outline.enabled"},
        Rejected{"hatchlight/1 1 0 set outline.width_px=-1", "outline.width_px"},
        Rejected{"hatchlight/1 1 0 set glow.enabled=2", "glow.enabled"},
        Rejected{"hatchlight/1 1 0 set light.azimuth=1 light.azimuth=2", "light.azimuth"},
        Rejected{"hatchlight/1 1 0 get technique technique", "technique"},
        Rejected{"hatchlight/1 1 0 devices gpio.knob0", "gpio.knob0"},
        Rejected{"hatchlight/1 1 0 devices =connected", "=connected"},
        Rejected{"hatchlight/1 1 0 devices hid.dial=present", "hid.dial"},
        Rejected{"hatchlight/1 1 0 devices hid/dial=absent", "hid/dial"},
        Rejected{"hatchlight/1 1 0 devices a=absent a=connected", "a"},
        Rejected{"hatchlight/1 1 0 devices cam=connected:why", "cam"},
        Rejected{"hatchlight/1 1 0 devices cam=absent:50%", "cam"},
        Rejected{"hatchlight/1 1 0 devices cam=absent:%4", "cam"},
        Rejected{"hatchlight/1 1 0 devices cam=absent:%zz", "cam"},
        Rejected{"hatchlight/1 1 0 devices cam=absent:a,b", "cam"},
        Rejected{"hatchlight/1 1 0 devices cam=absent:" + std::string(257, 'x'), "cam"},
        Rejected{"hatchlight/1 1 0 devices cam=absentx", "cam"},
        Rejected{"hatchlight/1 1 0 set scene=", "scene"},
        Rejected{"hatchlight/1 1 0 set scene=a scene=b", "scene"},
        Rejected{"hatchlight/1 1 0 set scene=hard//x", "scene"},
        Rejected{"hatchlight/1 1 0 set scene=hard/../../x", "scene"},
        Rejected{"hatchlight/1 1 0 set scene=a$b", "scene"},
        Rejected{"hatchlight/1 1 0 set scene=" + std::string(1025, 'a'), "scene"},
        // A bad pair refuses the scene with it: all or nothing.
        Rejected{"hatchlight/1 1 0 set scene=default light.azimuth=400", "light.azimuth"}));

TEST(RequestRejected, ErrorCarriesSeqOnceItWasRead) {
  EXPECT_EQ(parse_request("hatchlight/1 42 0 set light.azimuth=400").error().seq, 42u);
  EXPECT_EQ(parse_request("hatchlight/1 42 x status").error().seq, 42u);
  EXPECT_EQ(parse_request("hatchlight/9 42 0 status").error().seq, 0u);
}

TEST(RequestAccepted, SetParsesTypedValues) {
  Result<Request, RequestError> parsed = parse_request(
      "hatchlight/1 7 123456789 set light.azimuth=35 light.elevation=-90 shadow.map_size=4096 "
      "outline.enabled=off technique=pcss");
  ASSERT_TRUE(parsed.ok()) << parsed.error().error.message;
  const Request& request = parsed.value();
  EXPECT_EQ(request.seq, 7u);
  EXPECT_EQ(request.t_ns, 123456789u);
  EXPECT_EQ(request.command, Command::Set);
  const Update expected = {{"light.azimuth", 35.0},
                           {"light.elevation", -90.0},
                           {"shadow.map_size", std::int64_t{4096}},
                           {"outline.enabled", false},
                           {"technique", std::string("pcss")}};
  EXPECT_EQ(request.assignments, expected);
}

TEST(RequestAccepted, Table) {
  for (const char* line : {
           "hatchlight/1 0 0 status",
           "hatchlight/1 18446744073709551615 18446744073709551615 status",
           "hatchlight/1 1 0 screenshot",
           "hatchlight/1 1 0 get light.azimuth",
           "hatchlight/1 1 0 get light.azimuth technique style",
           "hatchlight/1   1  0  set   light.azimuth=0  ",  // hand-typed spacing
           "hatchlight/1 1 0 set light.azimuth=359.999",
           "hatchlight/1 1 0 set light.azimuth=1e2",
           "hatchlight/1 1 0 set light.elevation=90 light.distance=0.5 light.radius=0",
           "hatchlight/1 1 0 set pcf.taps=1 shadow.map_size=256",
           "hatchlight/1 1 0 set glow.enabled=1 outline.enabled=true outline.width_px=8",
           "hatchlight/1 1 0 set mode=mixed style=copper technique=auto",
           "hatchlight/1 1 0 devices",
           "hatchlight/1 1 0 set scene=default",
           "hatchlight/1 1 0 set scene=hard/thin_caster light.azimuth=10",
           "hatchlight/1 1 0 set scene=/srv/exhibit/scenes/hall.toml",
           "hatchlight/1 1 0 set scene=./local.toml",
           "hatchlight/1 1 0 devices gpio.knob0=connected hid.dial-2=absent sim_timeline=connected",
           "hatchlight/1 1 0 devices camera.flashlight=absent:no%20camera%2C%20busy",
       }) {
    Result<Request, RequestError> parsed = parse_request(line);
    EXPECT_TRUE(parsed.ok()) << line << ": " << (parsed ? "" : parsed.error().error.message);
  }
}

TEST(RequestRoundTrip, ParseOfEncodeIsIdentity) {
  const std::vector<Request> requests = {
      {.seq = 1, .t_ns = 0, .command = Command::Status},
      {.seq = 2, .t_ns = 99, .command = Command::Screenshot},
      {.seq = 3, .t_ns = 5, .command = Command::Get, .keys = {"light.azimuth", "style"}},
      {.seq = 4,
       .t_ns = 7,
       .command = Command::Set,
       .assignments = {{"light.azimuth", 0.1 + 0.2},
                       {"light.elevation", -12.345678901234567},
                       {"pcf.taps", std::int64_t{64}},
                       {"glow.enabled", true},
                       {"technique", std::string("map")}}},
      {.seq = 5, .t_ns = 0, .command = Command::Devices},
      {.seq = 7, .t_ns = 3, .command = Command::Set, .scene = "analytic/sphere_over_plane"},
      {.seq = 8,
       .t_ns = 3,
       .command = Command::Set,
       .assignments = {{"technique", std::string("pcss")}},
       .scene = "/srv/hall.toml"},
      {.seq = 6,
       .t_ns = 0,
       .command = Command::Devices,
       .devices = {{"gpio.knob0", true}, {"hid.dial", false}}},
      {.seq = 9,
       .t_ns = 0,
       .command = Command::Devices,
       .devices = {{"camera.flashlight", false,
                    "camera plugin /opt/x y.so: ABI 2, expected 1 (100% sure)\t\x80"},
                   {"hid.dial", false, std::string(kMaxAbsentReasonBytes, ',')}}},
  };
  for (const Request& request : requests) {
    const std::string line = encode_request(request);
    Result<Request, RequestError> parsed = parse_request(line);
    ASSERT_TRUE(parsed.ok()) << line << ": " << parsed.error().error.message;
    EXPECT_EQ(parsed.value(), request) << line;
    EXPECT_EQ(encode_request(parsed.value()), line);
  }
}

TEST(RequestAccepted, AnAbsentDeviceSaysWhyInOneTokenOfEveryByte) {
  const std::string why = "camera plugin /tmp/a b.so: not installed, 100%";
  const std::string line =
      encode_request({.seq = 1,
                      .command = Command::Devices,
                      .devices = {{"camera.flashlight", false, why}, {"gpio.knob0", true}}});
  EXPECT_EQ(line,
            "hatchlight/1 1 0 devices camera.flashlight=absent:camera%20plugin%20/tmp/a%20b.so:"
            "%20not%20installed%2C%20100%25 gpio.knob0=connected");
  Result<Request, RequestError> parsed = parse_request(line);
  ASSERT_TRUE(parsed.ok()) << parsed.error().error.message;
  EXPECT_EQ(parsed.value().devices[0].absent_reason, why);
  // A reason longer than the cap is cut to it; a connected device's is not sent.
  const std::string cut =
      encode_request({.command = Command::Devices,
                      .devices = {{"a", false, std::string(kMaxAbsentReasonBytes + 9, 'x')},
                                  {"b", true, "ignored"}}});
  EXPECT_EQ(cut, "hatchlight/1 0 0 devices a=absent:" + std::string(kMaxAbsentReasonBytes, 'x') +
                     " b=connected");
}

TEST(RequestAccepted, SceneTravelsBesideTheAssignments) {
  Result<Request, RequestError> parsed =
      parse_request("hatchlight/1 3 0 set light.azimuth=10 scene=look_gallery");
  ASSERT_TRUE(parsed.ok()) << parsed.error().error.message;
  EXPECT_EQ(parsed.value().scene, std::optional<std::string>("look_gallery"));
  EXPECT_EQ(parsed.value().assignments, (Update{{"light.azimuth", 10.0}}));
}

TEST(SetArguments, CheckLikeTheSocketWithTheSameField) {
  const std::vector<std::string_view> good = {"scene=default", "pcf.taps=4"};
  Result<Request> request = parse_set_arguments(good);
  ASSERT_TRUE(request.ok()) << request.error().message;
  EXPECT_EQ(request.value().command, Command::Set);
  EXPECT_EQ(request.value().scene, std::optional<std::string>("default"));
  const std::vector<std::string_view> bad = {"scene=default", "pcf.taps=400"};
  EXPECT_EQ(parse_set_arguments(bad).error().field, "pcf.taps");
  EXPECT_EQ(parse_set_arguments({}).error().field, "arguments");
}

TEST(SceneReference, NamesStayUnderTheScenesFolderPathsAreSaidToBePaths) {
  EXPECT_FALSE(check_scene_name("hard/thin_caster").has_value());
  EXPECT_FALSE(check_scene_name("v1.2-hall_a").has_value());
  for (std::string_view path : {"/etc/x.toml", "./x", "x.toml", "../x"}) {
    ASSERT_TRUE(check_scene_name(path).has_value()) << path;
    EXPECT_EQ(check_scene_name(path)->field, "scene");
    EXPECT_NE(check_scene_name(path)->message.find("is a path"), std::string::npos);
    EXPECT_FALSE(check_scene_reference(path).has_value()) << path;  // the socket takes paths
  }
  for (std::string_view name : {"a/", "/", "a/./b", "a/../b", "a b", "hall?"}) {
    EXPECT_TRUE(check_scene_name(name).has_value()) << name;
  }
  EXPECT_TRUE(is_scene_path("/srv/a"));
  EXPECT_FALSE(is_scene_path("analytic/a"));
}

TEST(RequestRoundTrip, EveryDefaultValueSurvives) {
  Request request{.seq = 9, .command = Command::Set};
  for (const KeySpec& spec : vocabulary())
    request.assignments.push_back({std::string(spec.key), spec.default_value});
  Result<Request, RequestError> parsed = parse_request(encode_request(request));
  ASSERT_TRUE(parsed.ok()) << parsed.error().error.message;
  EXPECT_EQ(parsed.value(), request);
}

TEST(ReplyRoundTrip, ParseOfEncodeIsIdentity) {
  const std::vector<Reply> replies = {
      Reply::ok(1),
      Reply::ok(2, {{"light.azimuth", "35"}, {"frames", "1200"}, {"note", "a=b"}}),
      Reply::failure(3, {"light.azimuth", "out of range [0, 360): 400"}),
      Reply::failure(0, {"line", ""}),
      Reply::failure(4, {"rate", "  leading spaces kept"}),
      Reply::failure(6, {"=v", "expected key=value"}),  // found by fuzz_protocol
      Reply::png_header(5, 123456),
  };
  for (const Reply& reply : replies) {
    const std::string line = encode_reply(reply);
    Result<Reply> parsed = parse_reply(line);
    ASSERT_TRUE(parsed.ok()) << line << ": " << parsed.error().message;
    EXPECT_EQ(parsed.value(), reply) << line;
  }
}

TEST(ReplyEncoding, KeepsTheLineStructureWhateverTheContent) {
  const std::string line = encode_reply(Reply::ok(1, {{"scene name", "two words\n"}}));
  EXPECT_EQ(line, "ok 1 scene_name=two_words_");
  EXPECT_EQ(encode_reply(Reply::failure(2, {"a b", "line one\nline two"})),
            "error 2 a_b line one line two");
}

TEST(ReplyRejected, Table) {
  for (const auto& [line, field] :
       std::vector<std::pair<std::string, std::string>>{{"", "line"},
                                                        {"ok", "seq"},
                                                        {"ok x", "seq"},
                                                        {"ok 1 novalue", "novalue"},
                                                        {"ok 1 =v", "=v"},
                                                        {"error 1", "field"},
                                                        {"png 1", "nbytes"},
                                                        {"png 1 -4", "nbytes"},
                                                        {"png 1 99999999999", "nbytes"},
                                                        {"hello 1", "reply"}}) {
    Result<Reply> parsed = parse_reply(line);
    ASSERT_FALSE(parsed.ok()) << line;
    EXPECT_EQ(parsed.error().field, field) << line;
  }
}

}  // namespace
}  // namespace hatchlight::control
