// An OSC message turned into control updates: each value type from each OSC type that may
// carry it, and every refusal naming its field the way the control socket would.
#include <gtest/gtest.h>

#include "osc/osc_commands.h"

namespace hatchlight::osc {
namespace {

using control::Update;

Update set_of(const OscMessage& message) {
  control::Result<OscCommand> command = interpret(message);
  if (!command) {
    ADD_FAILURE() << message.address << ": " << command.error().field << ": "
                  << command.error().message;
    return {};
  }
  const auto* set = std::get_if<SetCommand>(&command.value());
  if (!set) ADD_FAILURE() << message.address << ": not a set";
  return set ? set->update : Update{};
}

control::Error error_of(const OscMessage& message) {
  control::Result<OscCommand> command = interpret(message);
  if (command) {
    ADD_FAILURE() << message.address << ": accepted";
    return {};
  }
  return command.error();
}

TEST(OscCommands, TheAddressNamesTheKey) {
  EXPECT_EQ(set_of({"/hatchlight/light/azimuth", {35.5f}}), (Update{{"light.azimuth", 35.5}}));
  EXPECT_EQ(set_of({"/hatchlight/technique", {std::string("map")}}),
            (Update{{"technique", std::string("map")}}));
  EXPECT_EQ(set_of({"/hatchlight/pcss/blocker_samples", {std::int32_t{8}}}),
            (Update{{"pcss.blocker_samples", std::int64_t{8}}}));
}

TEST(OscCommands, SetTakesKeyValuePairsAllOrNone) {
  EXPECT_EQ(set_of({"/hatchlight/set",
                    {std::string("light.elevation"), 20.0, std::string("glow.enabled"), true}}),
            (Update{{"light.elevation", 20.0}, {"glow.enabled", true}}));
  // One bad pair refuses the whole message, naming that pair's key.
  const control::Error error = error_of(
      {"/hatchlight/set", {std::string("light.elevation"), 20.0, std::string("pcf.taps"), 0}});
  EXPECT_EQ(error.field, "pcf.taps");
  EXPECT_EQ(error_of({"/hatchlight/set", {std::string("light.elevation")}}).field, "arguments");
  EXPECT_EQ(error_of({"/hatchlight/set", {1, 2.0f}}).field, "argument 1");
}

TEST(OscCommands, FloatKeysTakeAnyNumber) {
  for (const OscArgument& value : {OscArgument{std::int32_t{12}}, OscArgument{std::int64_t{12}},
                                   OscArgument{12.0f}, OscArgument{12.0}}) {
    EXPECT_EQ(set_of({"/hatchlight/light/elevation", {value}}), (Update{{"light.elevation", 12.0}}))
        << type_tag(value);
  }
  EXPECT_EQ(error_of({"/hatchlight/light/elevation", {std::string("12")}}).message,
            "expected float [-90, 90] (OSC i, h, f or d), got OSC type 's'");
  EXPECT_EQ(error_of({"/hatchlight/light/elevation", {true}}).field, "light.elevation");
}

TEST(OscCommands, IntKeysTakeIntegersAndWholeFloats) {
  EXPECT_EQ(set_of({"/hatchlight/pcf/taps", {std::int64_t{16}}}),
            (Update{{"pcf.taps", std::int64_t{16}}}));
  EXPECT_EQ(set_of({"/hatchlight/pcf/taps", {16.0f}}), (Update{{"pcf.taps", std::int64_t{16}}}));
  EXPECT_EQ(set_of({"/hatchlight/pcf/taps", {16.0}}), (Update{{"pcf.taps", std::int64_t{16}}}));
  EXPECT_EQ(error_of({"/hatchlight/pcf/taps", {16.5f}}).field, "pcf.taps");
  EXPECT_EQ(error_of({"/hatchlight/pcf/taps", {std::numeric_limits<float>::infinity()}}).field,
            "pcf.taps");
  EXPECT_EQ(error_of({"/hatchlight/pcf/taps", {1e30f}}).field, "pcf.taps");
}

TEST(OscCommands, BoolKeysTakeTrueFalseOrZeroOne) {
  EXPECT_EQ(set_of({"/hatchlight/glow/enabled", {true}}), (Update{{"glow.enabled", true}}));
  EXPECT_EQ(set_of({"/hatchlight/glow/enabled", {false}}), (Update{{"glow.enabled", false}}));
  EXPECT_EQ(set_of({"/hatchlight/glow/enabled", {1}}), (Update{{"glow.enabled", true}}));
  EXPECT_EQ(set_of({"/hatchlight/glow/enabled", {0}}), (Update{{"glow.enabled", false}}));
  EXPECT_EQ(error_of({"/hatchlight/glow/enabled", {2}}).field, "glow.enabled");
  EXPECT_EQ(error_of({"/hatchlight/glow/enabled", {1.0f}}).field, "glow.enabled");
}

TEST(OscCommands, EnumKeysTakeAChoiceOfTheVocabulary) {
  EXPECT_EQ(set_of({"/hatchlight/style", {std::string("copper")}}),
            (Update{{"style", std::string("copper")}}));
  const control::Error error = error_of({"/hatchlight/mode", {std::string("crayon")}});
  EXPECT_EQ(error.field, "mode");
  EXPECT_EQ(error.message, "unknown value 'crayon', expected normal|mixed");
  // The styles are the renderer's data: a name is passed on, a non-name refused here.
  EXPECT_EQ(set_of({"/hatchlight/style", {std::string("crayon")}}),
            (Update{{"style", std::string("crayon")}}));
  EXPECT_EQ(error_of({"/hatchlight/style", {std::string("Crayon!")}}).field, "style");
  EXPECT_EQ(error_of({"/hatchlight/style", {1}}).field, "style");
}

TEST(OscCommands, OutOfRangeAndNonFiniteAreRefusedInTheSocketsWords) {
  const control::Error range = error_of({"/hatchlight/light/azimuth", {360.0f}});
  EXPECT_EQ(range.field, "light.azimuth");
  EXPECT_EQ(range.message, "out of range [0, 360): 360");
  EXPECT_EQ(
      error_of({"/hatchlight/light/azimuth", {std::numeric_limits<double>::quiet_NaN()}}).message,
      "must be a finite number");
}

TEST(OscCommands, UnknownAddressesAndKeysAreNamed) {
  EXPECT_EQ(error_of({"/hatchlight/light/colour", {1.0f}}).field, "address");
  EXPECT_EQ(error_of({"/other/light/azimuth", {1.0f}}).field, "address");
  EXPECT_EQ(error_of({"/hatchlight/light.azimuth", {1.0f}}).field, "address");
  const control::Error unknown = error_of({"/hatchlight/set", {std::string("nope"), 1.0f}});
  EXPECT_EQ(unknown.field, "nope");
  EXPECT_EQ(unknown.message, "unknown key");
  EXPECT_EQ(error_of({"/hatchlight/light/azimuth", {}}).field, "light.azimuth");
  EXPECT_EQ(error_of({"/hatchlight/light/azimuth", {1.0f, 2.0f}}).field, "light.azimuth");
}

TEST(OscCommands, GetAndStatus) {
  control::Result<OscCommand> get = interpret({"/hatchlight/get", {std::string("pcf.taps")}});
  ASSERT_TRUE(get.ok());
  EXPECT_EQ(std::get<GetCommand>(get.value()).spec->key, "pcf.taps");
  EXPECT_EQ(error_of({"/hatchlight/get", {std::string("nope")}}).field, "nope");
  EXPECT_EQ(error_of({"/hatchlight/get", {}}).field, "arguments");
  ASSERT_TRUE(interpret({"/hatchlight/status", {}}).ok());
  EXPECT_EQ(error_of({"/hatchlight/status", {1}}).field, "arguments");
}

TEST(OscCommands, ValuesGoBackAsTheirKeysOscType) {
  EXPECT_EQ(to_argument(*control::find_key("light.azimuth"), 35.0), OscArgument{35.0f});
  EXPECT_EQ(to_argument(*control::find_key("pcf.taps"), std::int64_t{8}),
            OscArgument{std::int32_t{8}});
  EXPECT_EQ(to_argument(*control::find_key("glow.enabled"), true), OscArgument{true});
  EXPECT_EQ(to_argument(*control::find_key("style"), std::string("ink")),
            OscArgument{std::string("ink")});
}

TEST(OscCommands, RejectionsNameSenderAddressAndFieldInPrintableText) {
  EXPECT_EQ(describe_rejection("127.0.0.1:57120", "/hatchlight/light/azimuth",
                               {"light.azimuth", "out of range [0, 360): 400"}),
            "osc: 127.0.0.1:57120 /hatchlight/light/azimuth: light.azimuth: out of range "
            "[0, 360): 400");
  EXPECT_EQ(describe_rejection("10.0.0.2:9", "/a\nb", {"k\x1b", "m"}),
            "osc: 10.0.0.2:9 /a\\x0ab: k\\x1b: m");
  EXPECT_EQ(printable(std::string(500, 'a')).size(), 123u);
}

}  // namespace
}  // namespace hatchlight::osc
