#pragma once
// The schedule tests' time zone: set by TZ (a POSIX rule, so no tzdata is needed), and the
// process's own put back when the test ends.
#include <cstdlib>
#include <ctime>
#include <optional>
#include <string>

#include <gtest/gtest.h>

namespace hatchlight::app {

class TimeZoneTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (saved_) {
      setenv("TZ", saved_->c_str(), 1);
    } else {
      unsetenv("TZ");
    }
    tzset();
  }
  static void use_zone(const char* zone) {
    setenv("TZ", zone, 1);
    tzset();
  }

 private:
  std::optional<std::string> saved_ =
      getenv("TZ") ? std::optional<std::string>(getenv("TZ")) : std::nullopt;
};

}  // namespace hatchlight::app
