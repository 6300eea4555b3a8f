// evdev events to inputs, with generated input_event arrays (PowerMate, rotary-encoder, gpio-keys).
#include <gtest/gtest.h>

#include <linux/input.h>

#include "evdev/evdev_inputs.h"
#include "evdev/evdev_node.h"

namespace hatchlight::evdev {
namespace {

using mapping::InputEvent;
using mapping::TimedInput;

input_event raw(std::int64_t t_us, std::uint16_t type, std::uint16_t code, std::int32_t value) {
  input_event event{};
  event.input_event_sec = t_us / 1'000'000;
  event.input_event_usec = t_us % 1'000'000;
  event.type = type;
  event.code = code;
  event.value = value;
  return event;
}

std::vector<EvdevEvent> convert(const std::vector<input_event>& events) {
  std::vector<EvdevEvent> out;
  for (const input_event& event : events) out.push_back(to_evdev_event(event));
  return out;
}

EvdevRoutes powermate() {
  return {
      .turn_input = "knob0", .turn_axes = {REL_DIAL, REL_WHEEL, REL_X}, .button_input = "button0"};
}

TEST(EvdevInputs, PowerMateDialAndButtonPerFrame) {
  EvdevInputs inputs(powermate());
  const auto out = inputs.on_events(
      convert({raw(1'000'001, EV_REL, REL_DIAL, 1), raw(1'000'001, EV_REL, REL_DIAL, 2),
               raw(1'000'001, EV_SYN, SYN_REPORT, 0), raw(1'500'000, EV_KEY, BTN_0, 1),
               raw(1'500'000, EV_SYN, SYN_REPORT, 0), raw(1'600'000, EV_KEY, BTN_0, 2),
               raw(1'600'000, EV_SYN, SYN_REPORT, 0),  // auto-repeat: ignored
               raw(2'000'000, EV_KEY, BTN_0, 0), raw(2'000'000, EV_REL, REL_DIAL, -1),
               raw(2'000'000, EV_SYN, SYN_REPORT, 0)}));
  EXPECT_EQ(
      out,
      (std::vector<TimedInput>{
          {1'000'001'000,
           InputEvent{.input = "knob0", .kind = InputEvent::Kind::Turn, .detents = 3}},
          {1'500'000'000, InputEvent{.input = "button0", .kind = InputEvent::Kind::Press}},
          {2'000'000'000,
           InputEvent{.input = "knob0", .kind = InputEvent::Kind::Turn, .detents = -1}},
          {2'000'000'000, InputEvent{.input = "button0", .kind = InputEvent::Kind::Release}}}));
}

TEST(EvdevInputs, FrameWaitsForSynReportAcrossReads) {
  EvdevInputs inputs(powermate());
  EXPECT_TRUE(inputs.on_events(convert({raw(10, EV_REL, REL_X, 1)})).empty());
  const auto out = inputs.on_events(convert({raw(10, EV_SYN, SYN_REPORT, 0)}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].event.detents, 1);
}

TEST(EvdevInputs, SynDroppedDiscardsUpToTheNextReport) {
  EvdevInputs inputs(powermate());
  const auto out = inputs.on_events(convert(
      {raw(1, EV_REL, REL_DIAL, 5), raw(1, EV_SYN, SYN_DROPPED, 0), raw(2, EV_REL, REL_DIAL, 7),
       raw(2, EV_SYN, SYN_REPORT, 0), raw(3, EV_REL, REL_DIAL, 1), raw(3, EV_SYN, SYN_REPORT, 0)}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].event.detents, 1);
  EXPECT_EQ(out[0].t_ns, 3'000);
}

TEST(EvdevInputs, OtherAxesIgnoredInvertAndCountsPerDetent) {
  EvdevRoutes routes = powermate();
  routes.turn_axes = {REL_X};
  routes.invert = true;
  routes.counts_per_detent = 2;
  EvdevInputs inputs(routes);
  const auto out =
      inputs.on_events(convert({raw(1, EV_REL, REL_Y, 9), raw(1, EV_REL, REL_X, 3),
                                raw(1, EV_SYN, SYN_REPORT, 0),  // -3: -1, -1 pending
                                raw(2, EV_REL, REL_X, 1), raw(2, EV_SYN, SYN_REPORT, 0),  // -2: -1
                                raw(3, EV_MSC, MSC_SCAN, 4), raw(3, EV_SYN, SYN_REPORT, 0)}));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].event.detents, -1);
  EXPECT_EQ(out[1].event.detents, -1);
}

TEST(EvdevInputs, UnroutedKindsProduceNothing) {
  EvdevInputs inputs(EvdevRoutes{.turn_input = "", .turn_axes = {REL_X}, .button_input = ""});
  EXPECT_TRUE(inputs
                  .on_events(convert({raw(1, EV_REL, REL_X, 3), raw(1, EV_KEY, KEY_ENTER, 1),
                                      raw(1, EV_SYN, SYN_REPORT, 0)}))
                  .empty());
}

TEST(EvdevNode, MissingNodeIsAClearError) {
  try {
    EvdevNode node("/dev/input/no-such-event");
    FAIL() << "opened a node that does not exist";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/dev/input/no-such-event"), std::string::npos)
        << error.what();
  }
}

TEST(EvdevNode, NotAnEvdevNodeIsRejected) {
  EXPECT_THROW(EvdevNode("/dev/null"), std::runtime_error);
}

}  // namespace
}  // namespace hatchlight::evdev
