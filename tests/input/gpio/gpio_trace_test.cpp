#include "gpio/gpio_trace.h"

#include <gtest/gtest.h>

#include <sstream>

namespace hatchlight::gpio {
namespace {

GpioTrace parse(const std::string& text) {
  std::istringstream in(text);
  return parse_gpio_trace(in, "knob.trace");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const GpioTraceError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(GpioTrace, ReadsEventsCommentsAndInit) {
  const GpioTrace trace = parse(
      "# recorded on the bench\n"
      "init A=0 SW=1   # B keeps its default\n"
      "\n"
      "1000 A rising\n"
      "  900 B falling # out of order on purpose\n"
      "2000 SW falling\n");
  EXPECT_FALSE(trace.initial.a);
  EXPECT_TRUE(trace.initial.b);
  EXPECT_TRUE(trace.initial.sw);
  ASSERT_EQ(trace.events.size(), 3u);
  EXPECT_EQ(trace.events[0].t_ns, 1000);
  EXPECT_EQ(trace.events[0].line, EncoderLine::a);
  EXPECT_EQ(trace.events[0].edge, Edge::rising);
  EXPECT_EQ(trace.events[1].t_ns, 900);  // file order kept
  EXPECT_EQ(trace.events[1].line, EncoderLine::b);
  EXPECT_EQ(trace.events[2].line, EncoderLine::sw);
  EXPECT_EQ(trace.events[2].edge, Edge::falling);
}

TEST(GpioTrace, DefaultLevelsAreHigh) {
  const GpioTrace trace = parse("10 A falling\n");
  EXPECT_TRUE(trace.initial.a && trace.initial.b && trace.initial.sw);
}

TEST(GpioTrace, ErrorsNameFileLineAndField) {
  EXPECT_EQ(error_of("1 A rising\n2 A up\n"),
            "knob.trace:2: edge: expected rising or falling, got 'up'");
  EXPECT_EQ(error_of("\n\n5 C rising\n"), "knob.trace:3: line: expected A, B or SW, got 'C'");
  EXPECT_EQ(error_of("1.5 A rising\n"),
            "knob.trace:1: t_ns: expected a non-negative integer, got '1.5'");
  EXPECT_EQ(error_of("-4 A rising\n"),
            "knob.trace:1: t_ns: expected a non-negative integer, got '-4'");
  EXPECT_EQ(error_of("1 A\n"),
            "knob.trace:1: event: expected '<t_ns> <A|B|SW> <rising|falling>', got 2 fields");
  EXPECT_EQ(error_of("init A=2\n"), "knob.trace:1: init A: level must be 0 or 1, got 'A=2'");
  EXPECT_EQ(error_of("init X=1\n"), "knob.trace:1: init: expected A=, B= or SW=, got 'X=1'");
  EXPECT_EQ(error_of("1 A rising\ninit A=1\n"),
            "knob.trace:2: init: must come before the first event");
  EXPECT_EQ(error_of("init A=0\n# and B\ninit B=0\n"),
            "knob.trace:3: init: a second init line (the first is line 1); give all start "
            "levels on one");
}

TEST(GpioTrace, RefusesAnEdgeEarlierThanTheOneBeforeItOnItsLine) {
  // B's edges may be written a little before A's (the reorder window restores them) ...
  EXPECT_EQ(parse("1000 A falling\n900 B falling\n2000 A rising\n").events.size(), 3u);
  // ... but on one line the kernel queues edges in time order: one of these times is wrong.
  EXPECT_EQ(error_of("1000 A falling\n1500 B falling\n9000000 A rising\n2000 B rising\n"
                     "3000 A falling\n"),
            "knob.trace:5: t_ns: 3000 is earlier than the A edge before it (line 3, 9000000); "
            "one line's edges must be in time order");
  EXPECT_EQ(parse("5 A falling\n5 A rising\n").events.size(), 2u);  // equal times are in order
}

TEST(GpioTrace, RefusesMoreEventsThanItsCap) {
  std::string text;
  text.reserve((kMaxGpioTraceEvents + 1) * 12);
  for (std::size_t i = 0; i <= kMaxGpioTraceEvents; ++i) {
    text += std::to_string(i);
    text += i % 2 == 0 ? " A falling\n" : " A rising\n";
  }
  EXPECT_EQ(error_of(text), "knob.trace:" + std::to_string(kMaxGpioTraceEvents + 1) +
                                ": event: more than " + std::to_string(kMaxGpioTraceEvents) +
                                " events; at most that many in a trace");
}

}  // namespace
}  // namespace hatchlight::gpio
