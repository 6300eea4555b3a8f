#include "kiosk/renderer_config.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace hatchlight::app {
namespace {

class RendererConfigTest : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    std::ofstream(path_) << text;
    return path_.string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_ =
      std::filesystem::temp_directory_path() /
      ("hatchlight-config-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".toml");
};

TEST_F(RendererConfigTest, ShippedConfigLoadsWithAttractMode) {
  RendererConfig config = load_renderer_config(HATCHLIGHT_SOURCE_DIR "/config/hatchlight.toml");
  EXPECT_EQ(config.scene, "default");
  EXPECT_DOUBLE_EQ(config.attract.idle_minutes, 5.0);
  EXPECT_DOUBLE_EQ(config.attract.azimuth_deg_per_s, 3.0);
  EXPECT_TRUE(config.attract.enabled());
}

TEST_F(RendererConfigTest, AutoTechniqueSettings) {
  const RendererConfig shipped =
      load_renderer_config(HATCHLIGHT_SOURCE_DIR "/config/hatchlight.toml");
  EXPECT_EQ(shipped.auto_technique.cache_dir, "/var/cache/hatchlight");
  EXPECT_DOUBLE_EQ(shipped.auto_technique.frame_budget_ms, 33.0);
  const RendererConfig config =
      load_renderer_config(write("[auto]\ncache_dir = \"/tmp/c\"\nframe_budget_ms = 50\n"));
  EXPECT_EQ(config.auto_technique.cache_dir, "/tmp/c");
  EXPECT_DOUBLE_EQ(config.auto_technique.frame_budget_ms, 50.0);
  const std::vector<ConfigChange> changes = config_changes(RendererConfig{}, config);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[1].field, "auto.frame_budget_ms");
  EXPECT_TRUE(changes[1].live);
  std::string path = write("[exhibit]\nscene = \"default\"\n[auto]\nframe_budget_ms = 0\n");
  try {
    load_renderer_config(path);
    FAIL() << "a zero frame budget was accepted";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ":4: auto.frame_budget_ms: expected a number in [1, 10000]");
  }
  EXPECT_THROW(load_renderer_config(write("[auto]\nbudget_ms = 5\n")), ConfigError);
}

TEST_F(RendererConfigTest, AttractModeIsOffWithoutItsTable) {
  RendererConfig config = load_renderer_config(write("[exhibit]\nscene = \"default\"\n"));
  EXPECT_FALSE(config.attract.enabled());
}

TEST_F(RendererConfigTest, AcceptsFractionalMinutes) {
  RendererConfig config = load_renderer_config(write("[attract]\nidle_minutes = 0.5\n"));
  EXPECT_DOUBLE_EQ(config.attract.idle_minutes, 0.5);
}

TEST_F(RendererConfigTest, BadAttractValueNamesFileLineAndField) {
  std::string path = write("[exhibit]\nscene = \"default\"\n[attract]\nidle_minutes = -1\n");
  try {
    load_renderer_config(path);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ":4: attract.idle_minutes: expected a number in [0, 1440]");
  }
}

TEST_F(RendererConfigTest, NonNumericSpeedIsAnError) {
  std::string path = write("[attract]\nazimuth_deg_per_s = \"fast\"\n");
  EXPECT_THROW(load_renderer_config(path), ConfigError);
}

TEST_F(RendererConfigTest, UnknownAttractFieldIsAnError) {
  std::string path = write("[attract]\nidle_minute = 5\n");
  try {
    load_renderer_config(path);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), path + ":2: attract.idle_minute: unknown field");
  }
}

TEST_F(RendererConfigTest, AttractScenesAndDwellAreRead) {
  RendererConfig config = load_renderer_config(write(
      "[attract]\nidle_minutes = 5\nscenes = [\"default\", \"look_gallery\", \"/srv/a.toml\"]\n"
      "dwell_minutes = 3\n"));
  EXPECT_EQ(config.attract.scenes,
            (std::vector<std::string>{"default", "look_gallery", "/srv/a.toml"}));
  EXPECT_DOUBLE_EQ(config.attract.dwell_minutes, 3.0);
  EXPECT_TRUE(config.attract.rotates());
  EXPECT_FALSE(load_renderer_config(write("[attract]\nidle_minutes = 5\n")).attract.rotates());
}

TEST_F(RendererConfigTest, BadAttractScenesNameFileLineAndField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"scenes = [\"default\",\n  \"no_such_scene\"]\n",
       ":3: attract.scenes[1]: scene 'no_such_scene': no scenes/no_such_scene.toml in "},
      {"scenes = [\"default\", 3]\n", ":2: attract.scenes[1]: expected a scene name or path"},
      {"scenes = \"default\"\n", ":2: attract.scenes: expected an array of scene names"},
      {"scenes = [\"a/../b\"]\n", ":2: attract.scenes[0]: 'a/../b': a scene name is levels"},
      {"dwell_minutes = 0.5\n", ":2: attract.dwell_minutes: expected a number in [1, 1440]"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string path = write("[attract]\n" + text);
    try {
      load_renderer_config(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& error) {
      EXPECT_EQ(std::string(error.what()).rfind(path + expected, 0), 0u) << error.what();
    }
  }
}

TEST_F(RendererConfigTest, AttractScenesChangeLive) {
  RendererConfig before;
  RendererConfig after;
  after.attract.scenes = {"a", "b"};
  const std::vector<ConfigChange> changes = config_changes(before, after);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].field, "attract.scenes");
  EXPECT_EQ(changes[0].after, "[a, b]");
  EXPECT_TRUE(changes[0].live);
}

TEST_F(RendererConfigTest, MqttIsOffByDefaultAndInTheShippedConfig) {
  EXPECT_FALSE(load_renderer_config(write("[exhibit]\nscene = \"default\"\n")).mqtt.enabled);
  EXPECT_FALSE(load_renderer_config(HATCHLIGHT_SOURCE_DIR "/config/hatchlight.toml").mqtt.enabled);
}

TEST_F(RendererConfigTest, MqttSectionIsReadAndItsErrorsNameFileLineAndField) {
  RendererConfig config = load_renderer_config(
      write("[mqtt]\nenabled = true\nhost = \"techbox\"\nexhibit = \"gallery\"\nkiosk = \"k2\"\n"));
  EXPECT_TRUE(config.mqtt.enabled);
  EXPECT_EQ(config.mqtt.host, "techbox");
  EXPECT_EQ(config.mqtt.name, "k2");
  std::string path = write(
      "[exhibit]\nscene = \"default\"\n[mqtt]\nenabled = true\nexhibit = \"gallery\"\nport = 0\n");
  try {
    load_renderer_config(path);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), path + ":6: mqtt.port: must be an integer in 1..65535");
  }
}

// SIGHUP reads hatchlight.toml through this and keeps the current settings when it throws
// (kiosk_loop.cpp). A directory used to read as an empty file, which meant scene `default`.
TEST_F(RendererConfigTest, AFileOfTheWrongKindOrSizeIsRefusedByName) {
  const auto error_of = [](const std::string& path) {
    try {
      load_renderer_config(path);
    } catch (const ConfigError& error) {
      return std::string(error.what());
    }
    return std::string("loaded");
  };
  std::filesystem::create_directory(path_);
  EXPECT_EQ(error_of(path_.string()), path_.string() + ": is a directory, not a file");
  std::filesystem::remove(path_);
  ASSERT_EQ(::mkfifo(path_.c_str(), 0600), 0);
  EXPECT_EQ(error_of(path_.string()), path_.string() + ": is a FIFO, not a file");
  std::filesystem::remove(path_);
  std::filesystem::resize_file(write(""), 4'000'001);
  EXPECT_EQ(error_of(path_.string()),
            path_.string() + ": 4.1 MB; at most 4 MB for a settings file");
  std::filesystem::resize_file(path_, 0);
  if (::geteuid() != 0) {
    ::chmod(path_.c_str(), 0);
    EXPECT_EQ(error_of(path_.string()), path_.string() + ": Permission denied");
  }
}

TEST(ConfigChanges, MqttTakesEffectAtTheNextStart) {
  RendererConfig before;
  RendererConfig after;
  after.mqtt.host = "techbox";
  std::vector<ConfigChange> changes = config_changes(before, after);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].field, "mqtt");
  EXPECT_FALSE(changes[0].live);
}

TEST(ConfigChanges, NoneBetweenEqualConfigs) {
  EXPECT_TRUE(config_changes(RendererConfig{}, RendererConfig{}).empty());
}

TEST_F(RendererConfigTest, IdleTimeoutIsReadCheckedAndLive) {
  EXPECT_EQ(load_renderer_config(HATCHLIGHT_SOURCE_DIR "/config/hatchlight.toml").idle_timeout_s,
            30);
  EXPECT_EQ(load_renderer_config(write("[exhibit]\nscene = \"default\"\n")).idle_timeout_s, 30);
  const RendererConfig config = load_renderer_config(write("[control]\nidle_timeout_s = 600\n"));
  EXPECT_EQ(config.idle_timeout_s, 600);
  const std::vector<ConfigChange> changes = config_changes(RendererConfig{}, config);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].field, "control.idle_timeout_s");
  EXPECT_EQ(changes[0].after, "600");
  EXPECT_TRUE(changes[0].live);
  for (const char* bad : {"14", "3601", "\"30\"", "2.5"}) {
    const std::string path =
        write(std::string("[control]\ngroup = \"hatchlight\"\nidle_timeout_s = ") + bad + "\n");
    try {
      load_renderer_config(path);
      ADD_FAILURE() << "idle_timeout_s = " << bad << " was accepted";
    } catch (const ConfigError& error) {
      EXPECT_TRUE(std::string(error.what()).starts_with(path + ":3: control.idle_timeout_s: "))
          << error.what();
    }
  }
}

TEST_F(RendererConfigTest, DisplayConnectorModeRotationAndMirror) {
  const RendererConfig shipped =
      load_renderer_config(HATCHLIGHT_SOURCE_DIR "/config/hatchlight.toml");
  EXPECT_EQ(shipped.connector, "");
  EXPECT_EQ(shipped.mode, "");
  EXPECT_TRUE(shipped.transform.identity());
  const RendererConfig config = load_renderer_config(
      write("[display]\nconnector = \"HDMI-A-2\"\nmode = \"1920x1080@50\"\nrotation = 90\n"
            "mirror = \"horizontal\"\n"));
  EXPECT_EQ(config.connector, "HDMI-A-2");
  EXPECT_EQ(config.mode, "1920x1080@50");
  EXPECT_EQ(config.transform, (platform::DisplayTransform{90, platform::Mirror::Horizontal}));
  // They take effect at the next start, like the rest of [display].
  const std::vector<ConfigChange> changes = config_changes(RendererConfig{}, config);
  ASSERT_EQ(changes.size(), 4u);
  EXPECT_EQ(changes[0].field, "display.connector");
  EXPECT_EQ(changes[2].field, "display.rotation");
  EXPECT_EQ(changes[2].after, "90");
  EXPECT_EQ(changes[3].field, "display.mirror");
  EXPECT_EQ(changes[3].before, "none");
  EXPECT_EQ(changes[3].after, "horizontal");
  for (const ConfigChange& change : changes) EXPECT_FALSE(change.live) << change.field;
}

TEST_F(RendererConfigTest, BadDisplayFieldsNameFileLineAndField) {
  const std::pair<const char*, const char*> cases[] = {
      {"rotation = 45", "display.rotation: expected 0, 90, 180 or 270"},
      {"rotation = 360", "display.rotation: expected an integer in [0, 270]"},
      {"rotation = \"90\"", "display.rotation: expected an integer in [0, 270]"},
      {"mirror = \"sideways\"",
       "display.mirror: expected none, horizontal or vertical, got 'sideways'"},
      {"mode = \"1920x1080@\"",
       "display.mode: expected WIDTHxHEIGHT or WIDTHxHEIGHT@HZ, e.g. \"1920x1080@60\" (an i "
       "after the height: interlaced), got '1920x1080@'"},
      {"connector = \"\"", "display.connector: "},
  };
  for (const auto& [line, message] : cases) {
    const std::string path = write(std::string("[display]\nplatform = \"kms\"\n") + line + "\n");
    try {
      load_renderer_config(path);
      ADD_FAILURE() << line << " was accepted";
    } catch (const ConfigError& error) {
      EXPECT_TRUE(std::string(error.what()).starts_with(path + ":3: " + message)) << error.what();
    }
  }
}

TEST(ConfigChanges, SceneAndAttractAreLiveDisplayIsNot) {
  RendererConfig before;
  RendererConfig after;
  after.scene = "hard/peter_panning";
  after.attract.idle_minutes = 2;
  after.width_px = 640;
  std::vector<ConfigChange> changes = config_changes(before, after);
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(changes[0].field, "display.width_px");
  EXPECT_EQ(changes[0].before, "1280");
  EXPECT_EQ(changes[0].after, "640");
  EXPECT_FALSE(changes[0].live);
  EXPECT_EQ(changes[1].field, "exhibit.scene");
  EXPECT_EQ(changes[1].after, "hard/peter_panning");
  EXPECT_TRUE(changes[1].live);
  EXPECT_EQ(changes[2].field, "attract.idle_minutes");
  EXPECT_EQ(changes[2].before, "0");
  EXPECT_EQ(changes[2].after, "2");
  EXPECT_TRUE(changes[2].live);
}

TEST_F(RendererConfigTest, ScheduleIsReadWithShorthandsAndClosures) {
  EXPECT_EQ(load_renderer_config(write("[exhibit]\nscene = \"default\"\n")).schedule,
            std::nullopt);  // no [schedule]: always open
  const RendererConfig config = load_renderer_config(
      write("[schedule]\nweekdays = [\"10:00-18:00\"]\nfriday = [\"10:00-12:00\", "
            "\"14:00-22:00\"]\nweekend = [\"22:00-02:00\"]\nsunday = []\n"
            "closed = [\"2026-12-25\", 2027-01-01]\n"));
  ASSERT_TRUE(config.schedule.has_value());
  const OpeningHours& hours = *config.schedule;
  EXPECT_EQ(hours.week[0], (std::vector<OpeningSpan>{{600, 1080}}));              // Monday
  EXPECT_EQ(hours.week[4], (std::vector<OpeningSpan>{{600, 720}, {840, 1320}}));  // Friday
  EXPECT_EQ(hours.week[5], (std::vector<OpeningSpan>{{1320, 120}}));              // Saturday
  EXPECT_TRUE(hours.week[6].empty());                                             // Sunday
  using namespace std::chrono_literals;
  EXPECT_EQ(hours.closed,
            (std::vector<std::chrono::year_month_day>{2026y / 12 / 25, 2027y / 1 / 1}));
  // A changed schedule applies at once on reload.
  const std::vector<ConfigChange> changes = config_changes(RendererConfig{}, config);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].field, "schedule");
  EXPECT_TRUE(changes[0].live);
}

TEST_F(RendererConfigTest, BadScheduleLinesNameFileLineAndField) {
  const std::pair<std::string, std::string> cases[] = {
      {"[schedule]\nmonday = [\"10:00-18:00\",\n  \"25:00-26:00\"]\n",
       ":3: schedule.monday: '25:00-26:00': expected \"HH:MM-HH:MM\" from 00:00 to 24:00, open "
       "and close different (a close before the open is the next day)"},
      {"[schedule]\ntuesday = \"10:00-18:00\"\n",
       ":2: schedule.tuesday: expected a list, e.g. [\"10:00-18:00\"], or [] for closed"},
      {"[schedule]\nweekdays = [10]\n",
       ":2: schedule.weekdays: expected \"HH:MM-HH:MM\" from 00:00 to 24:00, open and close "
       "different (a close before the open is the next day)"},
      {"[schedule]\nmonday = [\"10:00-18:00\"]\nclosed = [\"2026-02-30\"]\n",
       ":3: schedule.closed: '2026-02-30': expected a date YYYY-MM-DD"},
      {"[schedule]\nmonday = [\"10:00-18:00\"]\nmondays = []\n",
       ":3: schedule.mondays: unknown field"},
      {"[display]\nplatform = \"auto\"\n[schedule]\nsunday = []\n",
       ":3: schedule: no opening hours on any day; without [schedule] the exhibit is always open"},
      {"[schedule]\nmonday = [\"01:00-02:00\", \"02:00-03:00\", \"03:00-04:00\", "
       "\"04:00-05:00\", \"05:00-06:00\", \"06:00-07:00\", \"07:00-08:00\", \"08:00-09:00\", "
       "\"09:00-10:00\", \"10:00-11:00\", \"11:00-12:00\", \"12:00-13:00\", \"13:00-14:00\"]\n",
       ":2: schedule.monday: more than 12 entries"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string path = write(text);
    try {
      load_renderer_config(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& error) {
      EXPECT_EQ(std::string(error.what()), path + expected);
    }
  }
}

}  // namespace
}  // namespace hatchlight::app
