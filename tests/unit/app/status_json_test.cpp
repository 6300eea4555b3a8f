// `ctl status --json`: which values become numbers, and that the field order is kept.
#include <gtest/gtest.h>

#include "app/status_json.h"

namespace hatchlight::app {
namespace {

TEST(StatusJson, WholeNumbersAreNumbersAndTheRestStaysStrings) {
  EXPECT_EQ(status_json({{"fps", "60"},
                         {"frame_ms_median", "16.25"},
                         {"frames", "9007199254740993"},
                         {"technique", "pcf"},
                         {"version", "0.1.0+git.b08a148"},
                         {"rotation", "-90"},
                         {"scene_loading", "none"},
                         {"odd", "12abc"},
                         {"not_finite", "inf"},
                         {"empty", ""}}),
            R"({"fps":60,"frame_ms_median":16.25,"frames":9007199254740993,"technique":"pcf",)"
            R"("version":"0.1.0+git.b08a148","rotation":-90,"scene_loading":"none","odd":"12abc",)"
            R"("not_finite":"inf","empty":""})");
}

TEST(StatusJson, ValuesAreEscapedAsJsonStrings) {
  EXPECT_EQ(status_json({{"gl_renderer", "a \"quoted\" \\ name"}}),
            R"({"gl_renderer":"a \"quoted\" \\ name"})");
  EXPECT_EQ(status_json({}), "{}");
}

}  // namespace
}  // namespace hatchlight::app
