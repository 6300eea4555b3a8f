// The resolver carries each control's value, in its unit, into the layer's typed settings, and
// each key it reads has the type and unit the settings' field says.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "control/control_state.h"
#include "control/technique_names.h"
#include "control/vocabulary.h"
#include "frame/frame_settings.h"
#include "shadows/technique_registry.h"

namespace hatchlight {
namespace {

control::ControlState state_with(const control::Update& update) {
  control::ControlState state;
  const control::Result<control::ChangeSet> applied = state.apply(update);
  EXPECT_TRUE(applied) << applied.error().field << ": " << applied.error().message;
  return state;
}

TEST(FrameSettings, CarriesShadowValuesIntoTheTechniquesSettings) {
  const frame::FrameSettings settings =
      frame::resolve_frame_settings(state_with({{"technique", std::string("pcss")},
                                                {"pcf.taps", std::int64_t(12)},
                                                {"shadow.map_size", std::int64_t(2048)},
                                                {"pcss.blocker_samples", std::int64_t(5)},
                                                {"pcss.filter_samples", std::int64_t(7)},
                                                {"area.samples", std::int64_t(32)},
                                                {"volume.mode", std::string("zfail")},
                                                {"light.radius", 0.05},
                                                {"light.distance", 9.5}}));
  EXPECT_EQ(settings.technique, "pcss");
  EXPECT_EQ(settings.shadow.pcf.taps, 12);
  EXPECT_EQ(settings.shadow.map.map_size_texels, 2048);
  EXPECT_EQ(settings.shadow.pcss.blocker_taps, 5);
  EXPECT_EQ(settings.shadow.pcss.filter_taps, 7);
  EXPECT_EQ(settings.shadow.area.samples, 32);
  EXPECT_EQ(settings.shadow.volume.counting, shadows::VolumeCounting::ZFail);
  EXPECT_FLOAT_EQ(settings.shadow.pcss.light_radius_m, 0.05f);
  EXPECT_FLOAT_EQ(settings.shadow.pcss.light_distance_m, 9.5f);
  EXPECT_FLOAT_EQ(settings.shadow.area.light_radius_m, 0.05f);
  EXPECT_FLOAT_EQ(settings.shadow.area.light_distance_m, 9.5f);
}

TEST(FrameSettings, CarriesTheLightAsTheControlsHoldIt) {
  const frame::FrameSettings settings =
      frame::resolve_frame_settings(state_with({{"light.azimuth", 123.25},
                                                {"light.elevation", -12.5},
                                                {"light.distance", 3.75},
                                                {"light.radius", 0.05}}));
  EXPECT_EQ(settings.light.azimuth_deg, 123.25);
  EXPECT_EQ(settings.light.elevation_deg, -12.5);
  EXPECT_EQ(settings.light.distance_m, 3.75);
  EXPECT_EQ(settings.light.radius_m, 0.05);  // the control's double, not narrowed
}

TEST(FrameSettings, CarriesTheInkAndMode) {
  const frame::FrameSettings settings =
      frame::resolve_frame_settings(state_with({{"style", std::string("copper")},
                                                {"outline.enabled", false},
                                                {"outline.width_px", 3.5},
                                                {"glow.enabled", true},
                                                {"mode", std::string("mixed")}}));
  EXPECT_EQ(settings.ink.style_name, "copper");
  EXPECT_FALSE(settings.ink.outline_enabled);
  EXPECT_FLOAT_EQ(settings.ink.outline_width_px, 3.5f);
  EXPECT_TRUE(settings.ink.glow_enabled);
  EXPECT_EQ(settings.mode, frame::FrameMode::Mixed);
}

TEST(FrameSettings, DefaultStateResolvesToTheVocabularysDefaults) {
  const frame::FrameSettings settings = frame::resolve_frame_settings(control::ControlState{});
  EXPECT_EQ(settings.technique, "pcf");
  EXPECT_EQ(settings.mode, frame::FrameMode::Normal);
  EXPECT_EQ(settings.shadow.map.map_size_texels, 1024);
  EXPECT_EQ(settings.shadow.pcf.taps, 8);
  EXPECT_EQ(settings.shadow.volume.counting, shadows::VolumeCounting::Auto);
  EXPECT_EQ(settings.light.radius_m, 0.2);
  EXPECT_EQ(settings.ink.style_name, "ink");
  EXPECT_TRUE(settings.ink.outline_enabled);
  EXPECT_FALSE(settings.ink.glow_enabled);
}

TEST(FrameSettings, KeysHaveTheTypeAndUnitTheSettingsSay) {
  struct Expected {
    const char* key;
    control::ValueType type;
    const char* unit;  // the field's suffix: _deg, _m, _texels, _px
  };
  const Expected expected[] = {
      {"light.azimuth", control::ValueType::Float, "deg"},  // LightControls::azimuth_deg
      {"light.elevation", control::ValueType::Float, "deg"},
      {"light.distance", control::ValueType::Float, "m"},      // ::distance_m
      {"light.radius", control::ValueType::Float, "m"},        // ::radius_m, Pcss::light_radius_m
      {"shadow.map_size", control::ValueType::Int, "texels"},  // ::map_size_texels
      {"pcf.taps", control::ValueType::Int, ""},
      {"pcss.blocker_samples", control::ValueType::Int, ""},
      {"pcss.filter_samples", control::ValueType::Int, ""},
      {"area.samples", control::ValueType::Int, ""},
      {"volume.mode", control::ValueType::Enum, ""},
      {"technique", control::ValueType::Enum, ""},
      {"mode", control::ValueType::Enum, ""},
      {"style", control::ValueType::Enum, ""},
      {"outline.enabled", control::ValueType::Bool, ""},
      {"outline.width_px", control::ValueType::Float, "px"},  // InkSettings::outline_width_px
      {"glow.enabled", control::ValueType::Bool, ""},
  };
  for (const Expected& e : expected) {
    const control::KeySpec* spec = control::find_key(e.key);
    ASSERT_NE(spec, nullptr) << e.key;
    EXPECT_EQ(spec->type, e.type) << e.key;
    EXPECT_EQ(spec->unit, e.unit) << e.key;
  }
}

TEST(TechniqueNames, OneTableForTheVocabularyAndTheRegistry) {
  const control::KeySpec& technique = *control::find_key("technique");
  EXPECT_TRUE(std::equal(technique.choices.begin(), technique.choices.end(),
                         control::kTechniqueNames.begin(), control::kTechniqueNames.end()));
  const std::vector<std::string_view>& built = shadows::technique_names();
  EXPECT_TRUE(std::equal(built.begin(), built.end(), control::kDrawingTechniqueNames.begin(),
                         control::kDrawingTechniqueNames.end()));
  for (std::string_view name : control::kTechniqueNames) {
    const control::ControlState state = state_with({{"technique", std::string(name)}});
    EXPECT_EQ(frame::resolve_frame_settings(state).technique, name);
  }
}

}  // namespace
}  // namespace hatchlight
