// A technique whose shader fails to build on this GPU (injected with HATCHLIGHT_FAULT_SHADER,
// a real compile failure in the driver) is replaced by the next simpler technique, said in
// the log and in unavailable_techniques(); the frame is exactly what that technique draws.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "render_test_support.h"
#include "scene/scene_controls.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 160, kHeight = 90;

struct Shown {
  std::string technique;
  std::vector<float> visibility;
  std::vector<std::string> unavailable;
};

// Renders the default exhibit with `technique` while `broken` shaders fail to compile.
Shown render_with_broken(const std::string& broken, const std::string& technique) {
  if (broken.empty()) {
    unsetenv("HATCHLIGHT_FAULT_SHADER");
  } else {
    setenv("HATCHLIGHT_FAULT_SHADER", broken.c_str(), 1);
  }
  app::Exhibit exhibit = open_test_exhibit("default", kWidth, kHeight, {"technique=" + technique});
  exhibit.renderer->render(exhibit.controls);
  unsetenv("HATCHLIGHT_FAULT_SHADER");
  Shown shown{
      std::string(exhibit.renderer->active_technique()), exhibit.renderer->read_visibility(), {}};
  for (const auto& [name, why] : exhibit.renderer->unavailable_techniques()) {
    EXPECT_NE(why.find("failed to compile"), std::string::npos) << name << ": " << why;
    shown.unavailable.push_back(name);
  }
  return shown;
}

TEST(TechniqueFallback, BrokenPcssShowsPcfExactly) {
  Shown fallback = render_with_broken("pcss_visibility.frag", "pcss");
  EXPECT_EQ(fallback.technique, "pcf");
  EXPECT_EQ(fallback.unavailable, std::vector<std::string>{"pcss"});
  Shown pcf = render_with_broken("", "pcf");
  EXPECT_EQ(pcf.technique, "pcf");
  EXPECT_TRUE(pcf.unavailable.empty());
  ASSERT_EQ(fallback.visibility.size(), pcf.visibility.size());
  size_t differ = 0;
  for (size_t i = 0; i < pcf.visibility.size(); ++i) {
    if (fallback.visibility[i] != pcf.visibility[i]) {
      if (differ++ < 5)
        ADD_FAILURE() << "pixel " << i << ": " << fallback.visibility[i] << " vs "
                      << pcf.visibility[i];
    }
  }
  EXPECT_EQ(differ, 0u);
}

TEST(TechniqueFallback, WalksDownTheChainPastEveryBrokenStep) {
  // area → pcss → pcf → map → planar: the shadow-map family shares one visibility shader.
  Shown shown = render_with_broken(
      "area_sample_visibility.frag,pcss_visibility.frag,shadow_map_visibility.frag", "area");
  EXPECT_EQ(shown.technique, "planar");
  EXPECT_EQ(shown.unavailable, (std::vector<std::string>{"area", "map", "pcf", "pcss"}));
  EXPECT_EQ(shown.visibility, render_with_broken("", "planar").visibility);
}

TEST(TechniqueFallback, NothingBuildsMeansLitNotBlack) {
  Shown shown = render_with_broken(
      "planar_shadow.frag,shadow_map_visibility.frag,shadow_volume_visibility.frag", "volume");
  EXPECT_EQ(shown.technique, "none");
  size_t surface = 0;
  for (float v : shown.visibility) {
    if (v < 0.0f) continue;
    ++surface;
    ASSERT_EQ(v, 1.0f) << "unshadowed: every surface pixel lit";
  }
  EXPECT_GT(surface, size_t(kWidth * kHeight / 4));
}

}  // namespace
}  // namespace hatchlight::testing
