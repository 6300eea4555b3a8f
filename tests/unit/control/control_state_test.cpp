#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "control/control_state.h"
#include "control/protocol.h"

namespace hatchlight::control {
namespace {

TEST(Vocabulary, HasTheContractKeysWithTheirDefaults) {
  ControlState state;
  EXPECT_EQ(state.number("light.elevation"), 55.0);
  EXPECT_EQ(state.number("light.distance"), 6.0);
  EXPECT_EQ(state.number("light.radius"), 0.2);
  EXPECT_EQ(state.text("technique"), "pcf");
  EXPECT_EQ(state.integer("shadow.map_size"), 1024);
  EXPECT_EQ(state.integer("pcf.taps"), 8);
  EXPECT_EQ(state.text("style"), "ink");
  EXPECT_EQ(state.text("mode"), "normal");
  EXPECT_NO_THROW(state.boolean("outline.enabled"));
  EXPECT_NO_THROW(state.number("outline.width_px"));
  EXPECT_NO_THROW(state.boolean("glow.enabled"));
  EXPECT_TRUE(find_key("light.azimuth")->wraps);
}

TEST(Vocabulary, EveryDefaultIsValidAndKeysAreUnique) {
  std::set<std::string_view> keys;
  for (const KeySpec& spec : vocabulary()) {
    EXPECT_TRUE(keys.insert(spec.key).second) << spec.key;
    EXPECT_EQ(check_value(spec, spec.default_value), std::nullopt) << spec.key;
    EXPECT_FALSE(spec.help.empty()) << spec.key;
    Result<Value> reparsed = parse_value(spec, format_value(spec.default_value));
    ASSERT_TRUE(reparsed.ok()) << spec.key;
    EXPECT_EQ(reparsed.value(), spec.default_value) << spec.key;
  }
}

TEST(ControlState, ApplyReportsOnlyRealChanges) {
  ControlState state;
  Result<ChangeSet> changes =
      state.apply({{"light.azimuth", 35.0}, {"technique", std::string("pcf")}});
  ASSERT_TRUE(changes.ok());
  EXPECT_EQ(changes.value().keys(), std::vector<std::string_view>{"light.azimuth"});
  EXPECT_TRUE(changes.value().any_with_prefix("light."));
  EXPECT_FALSE(changes.value().any_with_prefix("outline."));
  EXPECT_EQ(state.number("light.azimuth"), 35.0);
  EXPECT_EQ(state.change_count(), 1u);

  Result<ChangeSet> same = state.apply({{"light.azimuth", 35.0}});
  ASSERT_TRUE(same.ok());
  EXPECT_TRUE(same.value().empty());
  EXPECT_EQ(state.change_count(), 1u);
}

TEST(ControlState, RejectedUpdateChangesNothing) {
  ControlState state;
  const std::string before = state.encode_all();
  const std::vector<std::pair<Update, std::string>> bad = {
      {{{"light.azimuth", 10.0}, {"light.elevation", 91.0}}, "light.elevation"},
      {{{"light.azimuth", 10.0}, {"light.azimuth", 11.0}}, "light.azimuth"},
      {{{"light.azimuth", 10.0}, {"nope", 1.0}}, "nope"},
      {{{"light.azimuth", 10.0}, {"pcf.taps", 3.0}}, "pcf.taps"},  // wrong type: float for int
      {{{"light.azimuth", std::numeric_limits<double>::quiet_NaN()}}, "light.azimuth"},
      {{{"light.distance", std::numeric_limits<double>::infinity()}}, "light.distance"},
      {{{"technique", std::string("nope")}}, "technique"},
  };
  for (const auto& [update, field] : bad) {
    Result<ChangeSet> result = state.apply(update);
    ASSERT_FALSE(result.ok()) << field;
    EXPECT_EQ(result.error().field, field);
    EXPECT_EQ(state.encode_all(), before) << field;
  }
  EXPECT_EQ(state.change_count(), 0u);
}

TEST(ControlState, EncodeAllIsAFullValidSet) {
  ControlState state;
  ASSERT_TRUE(state.apply({{"style", std::string("copper")}, {"pcf.taps", std::int64_t{16}}}).ok());
  Result<Request, RequestError> parsed =
      parse_request("hatchlight/1 1 0 set " + state.encode_all());
  ASSERT_TRUE(parsed.ok()) << parsed.error().error.message;
  EXPECT_EQ(parsed.value().assignments, state.snapshot());
  EXPECT_EQ(parsed.value().assignments.size(), vocabulary().size());

  ControlState other;
  ASSERT_TRUE(other.apply(parsed.value().assignments).ok());
  EXPECT_EQ(other.encode_all(), state.encode_all());
}

TEST(ControlState, GettersRefuseWrongTypeAndUnknownKey) {
  ControlState state;
  EXPECT_THROW(state.number("technique"), std::logic_error);
  EXPECT_THROW(state.integer("light.azimuth"), std::logic_error);
  EXPECT_THROW(state.value("light.height"), std::logic_error);
  const std::vector<std::string> keys = {"style", "light.elevation"};
  EXPECT_EQ(to_fields(state.values(keys)),
            (std::vector<ReplyField>{{"style", "ink"}, {"light.elevation", "55"}}));
}

// The styles are data: the contract takes any style name; a renderer holds the key to the
// styles it loaded, so a name it lacks is refused there with the names it has.
TEST(ControlState, AStyleNameIsHeldToTheStylesLoaded) {
  const KeySpec& style = *find_key("style");
  EXPECT_EQ(check_value(style, Value(std::string("charcoal"))), std::nullopt);
  EXPECT_NE(check_value(style, Value(std::string("Charcoal"))), std::nullopt);
  EXPECT_NE(check_value(style, Value(std::string(""))), std::nullopt);
  EXPECT_NE(check_value(style, Value(std::string(33, 'a'))), std::nullopt);
  EXPECT_NE(check_value(*find_key("mode"), Value(std::string("charcoal"))), std::nullopt);

  ControlState state;
  state.limit_choices("style", {"ink", "charcoal"});
  EXPECT_EQ(state.text("style"), "ink");
  ASSERT_TRUE(state.apply({{"style", std::string("charcoal")}}).ok());
  EXPECT_EQ(state.text("style"), "charcoal");
  Result<ChangeSet> refused = state.apply({{"style", std::string("copper")}});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().field, "style");
  EXPECT_EQ(refused.error().message, "unknown value 'copper', expected ink|charcoal");
  EXPECT_EQ(state.text("style"), "charcoal");

  ControlState copy = state;  // copies keep the limit
  EXPECT_FALSE(copy.apply({{"style", std::string("copper")}}).ok());

  ControlState without_ink;  // a file without [ink]: its first style is the value
  without_ink.limit_choices("style", {"zinc", "charcoal"});
  EXPECT_EQ(without_ink.text("style"), "zinc");
  EXPECT_THROW(without_ink.limit_choices("mode", {"normal"}), std::logic_error);
}

}  // namespace
}  // namespace hatchlight::control
