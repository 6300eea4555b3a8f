#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "mapping/mapping.h"
#include "sim/timeline.h"
#include "sim/timeline_player.h"

namespace hatchlight::sim {
namespace {

using namespace std::chrono_literals;
using mapping::InputEvent;

TEST(Timeline, ParsesEventsCommentsAndBlankLines) {
  auto timeline = parse_timeline(
      "# demo\n\n0.000 knob0 +1\n0.5\tknob0 -3   # back\n2.500 button0 press\n2.6 button0 release",
      "t");
  ASSERT_TRUE(timeline.ok()) << timeline.error().describe();
  const std::vector<TimelineEvent> expected = {
      {0ms, {"knob0", InputEvent::Kind::Turn, 1}, 3},
      {500ms, {"knob0", InputEvent::Kind::Turn, -3}, 4},
      {2500ms, {"button0", InputEvent::Kind::Press, 0}, 5},
      {2600ms, {"button0", InputEvent::Kind::Release, 0}, 6},
  };
  EXPECT_EQ(timeline.value().events, expected);
}

struct BadLine {
  std::string text;
  int line;
  std::string field;
};

class TimelineRejects : public testing::TestWithParam<BadLine> {};

TEST_P(TimelineRejects, NamingFileLineAndField) {
  auto timeline = parse_timeline(GetParam().text, "sim/bad.timeline");
  ASSERT_FALSE(timeline.ok()) << GetParam().text;
  EXPECT_EQ(timeline.error().line, GetParam().line) << timeline.error().describe();
  EXPECT_EQ(timeline.error().field, GetParam().field) << timeline.error().describe();
  EXPECT_EQ(timeline.error().describe().rfind(
                "sim/bad.timeline:" + std::to_string(GetParam().line) + ": ", 0),
            0u);
}

INSTANTIATE_TEST_SUITE_P(
    Table, TimelineRejects,
    testing::Values(BadLine{"0 knob0 +1\n1 knob0\n", 2, "line"},
                    BadLine{"# c\n\n0 knob0 +1 extra\n", 3, "line"},
                    BadLine{"x knob0 +1\n", 1, "time"}, BadLine{"-1 knob0 +1\n", 1, "time"},
                    BadLine{"nan knob0 +1\n", 1, "time"}, BadLine{"1e9 knob0 +1\n", 1, "time"},
                    BadLine{"2 knob0 +1\n1 knob0 +1\n", 2, "time"},
                    BadLine{"0 knob/0 +1\n", 1, "input"}, BadLine{"0 knob0 1\n", 1, "event"},
                    BadLine{"0 knob0 +0\n", 1, "event"}, BadLine{"0 knob0 +\n", 1, "event"},
                    BadLine{"0 knob0 +1.5\n", 1, "event"},
                    BadLine{"0 button0 push\n", 1, "event"}));

TEST(Timeline, UnreadableFileIsNamed) {
  auto timeline = read_timeline("/nonexistent/x.timeline");
  ASSERT_FALSE(timeline.ok());
  EXPECT_EQ(timeline.error().describe(), "/nonexistent/x.timeline: No such file or directory");
}

TEST(Timeline, MoreEventsThanTheCapAreRefusedWithTheNumbers) {
  std::string text;
  for (std::size_t i = 0; i <= kMaxTimelineEvents; ++i) text += "0 k +1\n";
  const auto timeline = parse_timeline(text, "long.timeline");
  ASSERT_FALSE(timeline.ok());
  EXPECT_EQ(timeline.error().describe(),
            "long.timeline:" + std::to_string(kMaxTimelineEvents + 1) + ": events: more than " +
                std::to_string(kMaxTimelineEvents) + " events; at most that many in a timeline");
}

TEST(Timeline, ADirectoryOrAFileOverTheCapIsRefusedUnread) {
  EXPECT_EQ(read_timeline("/tmp").error().describe(), "/tmp: is a directory, not a file");
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("huge-" + std::to_string(::getpid()) + ".timeline"))
                               .string();
  std::ofstream{path};
  std::filesystem::resize_file(path, 300'000'000);  // sparse: takes no disk
  EXPECT_EQ(read_timeline(path).error().describe(),
            path + ": 300 MB; at most 16 MB for a timeline");
  std::filesystem::remove(path);
}

TEST(TimelinePlayer, YieldsEventsWhenTheyComeDue) {
  auto timeline = parse_timeline("0 a +1\n0.1 a +2\n0.1 b press\n0.3 a -1\n", "t");
  ASSERT_TRUE(timeline.ok());
  TimelinePlayer player(timeline.value());
  EXPECT_EQ(player.duration(), 300ms);
  EXPECT_EQ(player.next_at(), 0ms);
  EXPECT_EQ(player.due(0ms).size(), 1u);
  EXPECT_TRUE(player.due(99ms).empty());
  EXPECT_EQ(player.next_at(), 100ms);
  const std::vector<TimelineEvent> both = player.due(100ms);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].event.detents, 2);
  EXPECT_EQ(both[1].event.input, "b");
  EXPECT_FALSE(player.finished());
  EXPECT_EQ(player.due(10s).size(), 1u);  // late: still delivered, once
  EXPECT_TRUE(player.finished());
  EXPECT_EQ(player.next_at(), std::nullopt);
  EXPECT_TRUE(player.due(20s).empty());
  player.rewind();
  EXPECT_EQ(player.due(1s).size(), 4u);
}

// The shipped demo timeline must do what the headless demo promises.
TEST(DefaultTimeline, TurnsTheLightAFullTurnAndFlipsTechnique) {
  auto timeline = read_timeline(HATCHLIGHT_SOURCE_DIR "/config/sim/default.timeline");
  ASSERT_TRUE(timeline.ok()) << timeline.error().describe();
  auto mapping = mapping::Mapping::load(HATCHLIGHT_SOURCE_DIR "/config/inputd.toml");
  ASSERT_TRUE(mapping.ok()) << mapping.error().describe();

  double azimuth_travel = 0.0;
  double previous_azimuth = 0.0;
  for (const control::Assignment& initial : mapping.value().full_state()) {
    if (initial.key == "light.azimuth") previous_azimuth = std::get<double>(initial.value);
  }
  std::set<std::string> techniques;
  int elevation_changes = 0;
  int knob0_events = 0;
  for (const TimelineEvent& event : timeline.value().events) {
    knob0_events += event.event.input == "knob0";
    for (const control::Assignment& update : mapping.value().apply(event.event)) {
      if (update.key == "light.azimuth") {
        double delta = std::get<double>(update.value) - previous_azimuth;
        if (delta < -180) delta += 360;
        azimuth_travel += delta;
        previous_azimuth = std::get<double>(update.value);
      }
      if (update.key == "technique") techniques.insert(std::get<std::string>(update.value));
      elevation_changes += update.key == "light.elevation";
    }
  }
  const double seconds = std::chrono::duration<double>(timeline.value().events.back().at).count();
  EXPECT_GT(azimuth_travel, 360.0);
  EXPECT_NEAR(seconds, 8.0, 1.0);
  EXPECT_NEAR(knob0_events / seconds, 30.0, 3.0);
  EXPECT_GE(elevation_changes, 3);
  EXPECT_EQ(techniques, (std::set<std::string>{"map", "pcf"}));
}

}  // namespace
}  // namespace hatchlight::sim
