// inputd.toml's [osc]: off and loopback-only by default; every field checked at its own line.
#include <gtest/gtest.h>

#include "inputd/device_config.h"

namespace hatchlight::inputd {
namespace {

osc::OscSettings parse_ok(const std::string& text) {
  auto config = parse_device_config(text, "inputd.toml");
  if (!config) ADD_FAILURE() << config.error().describe();
  return config ? config.value().osc : osc::OscSettings{};
}

std::string error_of(const std::string& text) {
  auto config = parse_device_config(text, "inputd.toml");
  if (config) {
    ADD_FAILURE() << "accepted: " << text;
    return {};
  }
  return config.error().describe();
}

TEST(OscSettings, OffAndLoopbackOnlyByDefault) {
  const osc::OscSettings none = parse_ok("");
  EXPECT_FALSE(none.enabled);
  EXPECT_EQ(none.bind, "127.0.0.1");
  EXPECT_EQ(none.port, 9000);
  EXPECT_EQ(none.allow, std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(parse_ok("[osc]\nenabled = true\n").allow, std::vector<std::string>{"127.0.0.1"});
}

TEST(OscSettings, ReadsEveryField) {
  const osc::OscSettings settings = parse_ok(
      "[osc]\nenabled = true\nbind = \"0.0.0.0\"\nport = 8000\n"
      "allow = [\"10.0.0.20\", \"0:0::1\", \"::ffff:192.168.1.5\", \"10.0.0.20\"]\n");
  EXPECT_TRUE(settings.enabled);
  EXPECT_EQ(settings.bind, "0.0.0.0");
  EXPECT_EQ(settings.port, 8000);
  // Written as the socket reads senders, each once.
  EXPECT_EQ(settings.allow, (std::vector<std::string>{"10.0.0.20", "::1", "192.168.1.5"}));
}

TEST(OscSettings, RejectsNamingLineAndField) {
  EXPECT_EQ(error_of("[osc]\nenabled = true\nport = 0\n"),
            "inputd.toml:3: osc.port: must be an integer in 1..65535");
  EXPECT_EQ(error_of("[osc]\nbind = \"localhost\"\n").substr(0, 42),
            "inputd.toml:2: osc.bind: must be a numeric");
  EXPECT_EQ(error_of("[osc]\nallow = [\"127.0.0.1\", \"kiosk.local\"]\n").substr(0, 32),
            "inputd.toml:2: osc.allow[1]: mus");
  EXPECT_EQ(error_of("[osc]\nallow = \"127.0.0.1\"\n"),
            "inputd.toml:2: osc.allow: expected a list of addresses, e.g. [\"127.0.0.1\"]");
  EXPECT_EQ(error_of("[osc]\nenabled = true\nallow = []\n"),
            "inputd.toml:3: osc.allow: empty: no sender could use OSC");
  EXPECT_EQ(error_of("[osc]\nenabled = 1\n").substr(0, 31), "inputd.toml:2: osc.enabled: mus");
  EXPECT_NE(error_of("[osc]\nprot = 9000\n").find("inputd.toml:2: osc.prot: unknown field"),
            std::string::npos);
  std::string many = "[osc]\nallow = [";
  for (int i = 0; i <= static_cast<int>(osc::kMaxAllowedSenders); ++i) {
    many += "\"10.0.0." + std::to_string(i) + "\",";
  }
  EXPECT_EQ(error_of(many + "]\n"), "inputd.toml:2: osc.allow: more than 64 senders");
}

}  // namespace
}  // namespace hatchlight::inputd
