// A GPIO knob's edges to inputs: detents on the turn input, debounced switch on the button input.
#include <gtest/gtest.h>

#include "gpio/gpio_knob_inputs.h"

namespace hatchlight::gpio {
namespace {

using mapping::InputEvent;

GpioKnobSetup knob() {
  return {.turn_input = "knob0",
          .button_input = "button0",
          .encoder = {},
          .acceleration = std::nullopt,
          .button = {.debounce_ns = 5'000'000, .long_press_ns = 800'000'000, .active_low = true}};
}

// One clockwise detent (A falls first from rest 11), edges 1 ms apart from t0.
std::vector<EdgeEvent> clockwise_detent(std::int64_t t0) {
  return {{t0, EncoderLine::a, Edge::falling},
          {t0 + 1'000'000, EncoderLine::b, Edge::falling},
          {t0 + 2'000'000, EncoderLine::a, Edge::rising},
          {t0 + 3'000'000, EncoderLine::b, Edge::rising}};
}

TEST(GpioKnobInputs, DetentAfterTheReorderWindowAndDeadlines) {
  GpioKnobInputs inputs(knob(), LineLevels{});
  const auto edges = clockwise_detent(1'000'000'000);
  EXPECT_TRUE(inputs.on_edges(edges).empty()) << "the last edge is held for the reorder window";
  ASSERT_TRUE(inputs.next_deadline_ns());
  const std::int64_t due = *inputs.next_deadline_ns();
  EXPECT_EQ(due, edges.back().t_ns + RotaryEncoderConfig{}.reorder_window_ns);
  const auto out = inputs.advance_to(due);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].event,
            (InputEvent{.input = "knob0", .kind = InputEvent::Kind::Turn, .detents = 1}));
  EXPECT_EQ(out[0].t_ns, edges.back().t_ns) << "timed at the edge, not when released";
  EXPECT_FALSE(inputs.next_deadline_ns());
}

TEST(GpioKnobInputs, SwitchBounceGivesOnePressAndOneRelease) {
  GpioKnobInputs inputs(knob(), LineLevels{});
  const std::int64_t t0 = 2'000'000'000;
  std::vector<EdgeEvent> bounce;
  for (int i = 0; i < 6; ++i)
    bounce.push_back({t0 + i * 200'000, EncoderLine::sw, i % 2 ? Edge::rising : Edge::falling});
  bounce.push_back({t0 + 1'200'000, EncoderLine::sw, Edge::falling});
  EXPECT_TRUE(inputs.on_edges(bounce).empty());
  auto out = inputs.advance_to(t0 + 50'000'000);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].event.kind, InputEvent::Kind::Press);
  EXPECT_EQ(out[0].event.input, "button0");
  const std::vector<EdgeEvent> release = {{t0 + 100'000'000, EncoderLine::sw, Edge::rising}};
  inputs.on_edges(release);
  out = inputs.advance_to(
      t0 + 2'000'000'000);  // long after: the debouncer's long press is not passed on
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].event.kind, InputEvent::Kind::Release);
}

TEST(GpioKnobInputs, AccelerationMultipliesFastDetents) {
  GpioKnobSetup setup = knob();
  setup.acceleration = AccelerationConfig{};
  GpioKnobInputs inputs(setup, LineLevels{});
  std::int64_t total = 0;
  for (int i = 0; i < 10; ++i) {
    for (const auto& in : inputs.on_edges(clockwise_detent(1'000'000'000 + i * 4'000'000)))
      total += in.event.detents;
  }
  for (const auto& in : inputs.advance_to(2'000'000'000)) total += in.event.detents;
  EXPECT_GT(total, 10) << "250 detents/s is fast: more than one unit per detent";
}

}  // namespace
}  // namespace hatchlight::gpio
