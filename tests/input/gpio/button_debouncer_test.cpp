#include "gpio/button_debouncer.h"

#include <gtest/gtest.h>

namespace hatchlight::gpio {
namespace {

constexpr std::int64_t kMs = 1'000'000;

ButtonConfig config() {
  ButtonConfig c;
  c.debounce_ns = 5 * kMs;
  c.long_press_ns = 800 * kMs;
  return c;
}

using Events = std::vector<ButtonEvent>;

TEST(ButtonDebouncer, BouncyPressIsOnePressOnceSettled) {
  ButtonDebouncer button(config(), true);  // released: pull-up high
  EXPECT_TRUE(button.on_level(100 * kMs, false).empty());
  EXPECT_TRUE(button.on_level(101 * kMs, true).empty());
  EXPECT_TRUE(button.on_level(102 * kMs, false).empty());
  EXPECT_EQ(button.next_deadline_ns(), 107 * kMs);
  EXPECT_TRUE(button.advance_to(106 * kMs).empty());
  EXPECT_EQ(button.advance_to(107 * kMs), (Events{{107 * kMs, ButtonEventKind::pressed}}));
  EXPECT_TRUE(button.is_pressed());
}

TEST(ButtonDebouncer, GlitchShorterThanDebounceIsIgnored) {
  ButtonDebouncer button(config(), true);
  button.on_level(100 * kMs, false);
  button.on_level(103 * kMs, true);
  EXPECT_TRUE(button.advance_to(200 * kMs).empty());
  EXPECT_FALSE(button.next_deadline_ns().has_value());
}

TEST(ButtonDebouncer, LongPressFiresOnceThenRelease) {
  ButtonDebouncer button(config(), true);
  button.on_level(0, false);
  // One late call fires both timers in time order.
  EXPECT_EQ(button.advance_to(900 * kMs), (Events{{5 * kMs, ButtonEventKind::pressed},
                                                  {805 * kMs, ButtonEventKind::long_press}}));
  EXPECT_TRUE(button.advance_to(2000 * kMs).empty());
  EXPECT_TRUE(button.on_level(2000 * kMs, true).empty());
  EXPECT_EQ(button.advance_to(2005 * kMs), (Events{{2005 * kMs, ButtonEventKind::released}}));
}

TEST(ButtonDebouncer, ShortPressHasNoLongPress) {
  ButtonDebouncer button(config(), true);
  button.on_level(0, false);
  button.on_level(300 * kMs, true);  // fires the press on the way
  EXPECT_EQ(button.advance_to(2000 * kMs), (Events{{305 * kMs, ButtonEventKind::released}}));
}

TEST(ButtonDebouncer, ActiveHighWiring) {
  ButtonConfig c = config();
  c.active_low = false;
  ButtonDebouncer button(c, false);
  button.on_level(0, true);
  EXPECT_EQ(button.advance_to(5 * kMs), (Events{{5 * kMs, ButtonEventKind::pressed}}));
}

}  // namespace
}  // namespace hatchlight::gpio
