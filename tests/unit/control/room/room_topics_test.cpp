#include "control/room/room_topics.h"

#include <gtest/gtest.h>

namespace hatchlight::control::room {
namespace {

TEST(RoomTopics, BuildsTheThreeTopicsOfAnExhibit) {
  EXPECT_EQ(control_topic("hatchlight", "gallery"), "hatchlight/gallery/control");
  EXPECT_EQ(status_topic("museum/hatchlight", "gallery", "kiosk1"),
            "museum/hatchlight/gallery/status/kiosk1");
  EXPECT_EQ(status_filter("hatchlight", "gallery"), "hatchlight/gallery/status/+");
}

TEST(RoomTopics, ReadsTheKioskBackFromAStatusTopic) {
  EXPECT_EQ(kiosk_of_status_topic("hatchlight", "gallery", "hatchlight/gallery/status/k-2"), "k-2");
  EXPECT_FALSE(kiosk_of_status_topic("hatchlight", "gallery", "hatchlight/gallery/control"));
  EXPECT_FALSE(kiosk_of_status_topic("hatchlight", "gallery", "hatchlight/other/status/k1"));
  EXPECT_FALSE(kiosk_of_status_topic("hatchlight", "gallery", "hatchlight/gallery/status/a/b"));
}

TEST(RoomTopics, NamesCannotInjectWildcardsOrLevels) {
  EXPECT_FALSE(check_name("exhibit", "gallery-2.east_wing"));
  for (const char* bad : {"", "a/b", "+", "#", "a b", "$SYS", "caf\xc3\xa9"}) {
    std::optional<Error> error = check_name("exhibit", bad);
    ASSERT_TRUE(error) << bad;
    EXPECT_EQ(error->field, "exhibit");
  }
  EXPECT_TRUE(check_name("kiosk", std::string(65, 'k')));
}

TEST(RoomTopics, PrefixIsLevelsOfNames) {
  EXPECT_FALSE(check_prefix("prefix", "hatchlight"));
  EXPECT_FALSE(check_prefix("prefix", "museum/hatchlight"));
  for (const char* bad : {"", "/hatchlight", "hatchlight/", "a//b", "a/+/b", "#", "$SYS/x"}) {
    EXPECT_TRUE(check_prefix("prefix", bad)) << bad;
  }
  EXPECT_TRUE(check_prefix("prefix", std::string(129, 'p')));
}

}  // namespace
}  // namespace hatchlight::control::room
