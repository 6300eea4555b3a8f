#include "control/room/mqtt_settings.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace hatchlight::control::room {
namespace {

class MqttSettingsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hatchlight-mqtt-settings-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text, mode_t mode) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    chmod(path.c_str(), mode);
    return path;
  }

  Result<MqttSettings, SettingsError> read(const std::string& text,
                                           MqttRole role = MqttRole::Kiosk) {
    return read_mqtt_section(toml::parse(std::string_view(text), std::string_view("room.toml")),
                             "room.toml", role);
  }

  std::string error_of(const std::string& text, MqttRole role = MqttRole::Kiosk) {
    auto settings = read(text, role);
    return settings ? "accepted" : settings.error().describe();
  }

  std::string dir_;
};

TEST_F(MqttSettingsTest, DisabledByDefault) {
  auto settings = read("[display]\nplatform = \"auto\"\n");
  ASSERT_TRUE(settings);
  EXPECT_FALSE(settings.value().enabled);
}

TEST_F(MqttSettingsTest, ReadsAKioskSectionWithPasswordFileAndTls) {
  const std::string password = write("mqtt.password", "s3cret\n", 0640);
  const std::string ca = write("ca.crt", "not checked here\n", 0644);
  auto settings =
      read("[mqtt]\nenabled = true\nhost = \"techbox\"\nca_file = \"" + ca +
           "\"\nusername = \"kiosk1\"\npassword_file = \"" + password +
           "\"\nprefix = \"museum/hatchlight\"\nexhibit = \"gallery\"\nkiosk = \"kiosk1\"\n");
  ASSERT_TRUE(settings) << settings.error().describe();
  EXPECT_EQ(settings.value().port, 8883);  // TLS default
  EXPECT_EQ(settings.value().password, "s3cret");
  EXPECT_EQ(settings.value().name, "kiosk1");
  EXPECT_EQ(settings.value().prefix, "museum/hatchlight");
}

TEST_F(MqttSettingsTest, ErrorsNameFileLineAndField) {
  EXPECT_EQ(error_of("[mqtt]\nenabled = true\nexhibit = \"gallery\"\nport = 70000\n"),
            "room.toml:4: mqtt.port: must be an integer in 1..65535");
  EXPECT_EQ(error_of("[mqtt]\nenabled = true\n"),
            "room.toml:1: mqtt.exhibit: missing: the exhibit's name (a topic level)");
  EXPECT_EQ(error_of("[mqtt]\nexhibit = \"a/#\"\n"),
            "room.toml:2: mqtt.exhibit: must be 1 to 64 of A-Z a-z 0-9 . _ - (one topic level)");
  EXPECT_EQ(error_of("[mqtt]\nprefix = \"a//b\"\n").substr(0, 25), "room.toml:2: mqtt.prefix:");
  EXPECT_EQ(error_of("[mqtt]\nenabled = 1\n"), "room.toml:2: mqtt.enabled: must be true or false");
  EXPECT_EQ(error_of("[mqtt]\nhots = \"x\"\n").substr(0, 39),
            "room.toml:2: mqtt.hots: unknown field (");
  EXPECT_EQ(error_of("[mqtt]\nstatus_interval_s = 1\n", MqttRole::Publisher).substr(0, 44),
            "room.toml:2: mqtt.status_interval_s: unknown");
  EXPECT_EQ(error_of("[mqtt]\norigin = \"dial\"\n", MqttRole::Kiosk).substr(0, 33),
            "room.toml:2: mqtt.origin: unknown");
  EXPECT_EQ(error_of("[mqtt]\npassword_file = \"/x\"\n"),
            "room.toml:2: mqtt.username: missing: password_file needs a username");
}

TEST_F(MqttSettingsTest, PasswordNeverInTheConfigItself) {
  EXPECT_EQ(error_of("[mqtt]\nusername = \"k\"\npassword = \"hunter2\"\n"),
            "room.toml:3: mqtt.password: put the password in a file named by password_file (mode "
            "0600 or 0640), "
            "not here");
}

TEST_F(MqttSettingsTest, RefusesAPasswordFileOthersCanRead) {
  const std::string password = write("mqtt.password", "s3cret\n", 0644);
  const std::string error =
      error_of("[mqtt]\nenabled = true\nexhibit = \"g\"\nusername = \"k\"\npassword_file = \"" +
               password + "\"\n");
  EXPECT_NE(error.find("room.toml:5: mqtt.password_file: " + password +
                       ": mode 0644 lets other users read"),
            std::string::npos)
      << error;
  EXPECT_EQ(error.find("s3cret"), std::string::npos)
      << "the password must not appear in the message";
  chmod(password.c_str(), 0600);
  EXPECT_EQ(
      error_of("[mqtt]\nenabled = true\nexhibit = \"g\"\nusername = \"k\"\npassword_file = \"" +
               password + "\"\n"),
      "accepted");
}

TEST_F(MqttSettingsTest, MissingOrEmptyPasswordFileIsNamed) {
  EXPECT_FALSE(read_password_file(dir_ + "/absent"));
  EXPECT_FALSE(read_password_file(dir_));  // a directory
  const std::string empty = write("empty.password", "\n", 0600);
  EXPECT_EQ(read_password_file(empty).error().describe(),
            empty + ":1: the first line (the password) is empty");
}

TEST_F(MqttSettingsTest, UnreadableCaFileIsNamed) {
  EXPECT_EQ(
      error_of("[mqtt]\nenabled = true\nexhibit = \"g\"\nca_file = \"" + dir_ + "/none.crt\"\n"),
      "room.toml:4: mqtt.ca_file: cannot read '" + dir_ + "/none.crt'");
}

}  // namespace
}  // namespace hatchlight::control::room
