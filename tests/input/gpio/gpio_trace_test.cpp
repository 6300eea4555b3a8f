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
}

}  // namespace
}  // namespace hatchlight::gpio
