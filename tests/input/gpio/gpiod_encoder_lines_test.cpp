// The libgpiod backend needs a real GPIO chip; CI has none, so most of this skips.
#include "gpio/gpiod_encoder_lines.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace hatchlight::gpio {
namespace {

bool any_gpiochip() {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", error)) {
    if (entry.path().filename().string().rfind("gpiochip", 0) == 0) return true;
  }
  return false;
}

TEST(GpiodEncoderLines, MissingChipIsAClearError) {
  try {
    GpiodEncoderLines lines(EncoderPins{"no-such-gpiochip", 0, 1, 2});
    FAIL() << "opened a chip that does not exist";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("no-such-gpiochip"), std::string::npos)
        << error.what();
  }
}

// On a bench machine: HATCHLIGHT_TEST_GPIO="<chip> <A> <B> <SW>" names an encoder's wiring.
TEST(GpiodEncoderLines, RequestsWiredEncoderAndPollsIt) {
  if (!any_gpiochip())
    GTEST_SKIP() << "no /dev/gpiochip*: the libgpiod backend needs GPIO hardware";
  const char* wiring = std::getenv("HATCHLIGHT_TEST_GPIO");
  if (wiring == nullptr)
    GTEST_SKIP() << "set HATCHLIGHT_TEST_GPIO=\"<chip> <A> <B> <SW>\" to test on this machine";
  EncoderPins pins;
  unsigned sw = 0;
  std::istringstream(wiring) >> pins.chip >> pins.a >> pins.b >> sw;
  pins.sw = sw;
  GpiodEncoderLines lines(pins);
  EXPECT_EQ(lines.event_fds().size(), 3u);
  // The knob at rest: pulled up, and no edges in 10 ms.
  EXPECT_TRUE(lines.levels_at_start().a && lines.levels_at_start().b)
      << "encoder not at rest or no pull-up";
  EXPECT_TRUE(lines.wait_for_edges(10).empty());
}

}  // namespace
}  // namespace hatchlight::gpio
