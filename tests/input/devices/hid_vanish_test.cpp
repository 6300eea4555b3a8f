// Fault: a HID controller unplugged mid-read. Generated reports of a dial controller are fed
// to a HidSource through a socket that delivers one report per read, like hidraw; closing the
// far end with reports still queued is the unplug. Every report sent before it is delivered,
// the source says it is gone (the daemon then drops it and waits for it to come back), and
// nothing throws.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <random>

#include "inputd/hid_source.h"
#include "knob_box_descriptor.h"

namespace hatchlight::inputd {
namespace {

int detents(const std::vector<mapping::TimedInput>& inputs) {
  int total = 0;
  for (const mapping::TimedInput& input : inputs) total += input.event.detents;
  return total;
}

TEST(HidVanish, UnpluggedMidReadDeliversWhatWasSentThenReportsGone) {
  const hid::ReportDescriptor descriptor = hid::parse_report_descriptor(hid::kKnobBox);
  const std::vector<hid::HidRoute> routes = {{.usage = hid::kDial, .input = "knob0"}};
  int ends[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, ends), 0);
  control::UniqueFd device_end(ends[1]);
  HidSource source(
      hid::HidrawNode(control::UniqueFd(ends[0]), {.path = "/dev/hidraw-test",
                                                   .name = "knob box",
                                                   .vendor_id = 1,
                                                   .product_id = 2,
                                                   .report_descriptor = hid::kKnobBox}),
      descriptor, routes);
  // A visitor's turns: dial deltas of -5..+5 per report.
  std::mt19937 rng(7);
  auto turn = [&] {
    const int delta = std::uniform_int_distribution<int>(-5, 5)(rng);
    const std::uint8_t report[] = {0x00, std::uint8_t(std::int8_t(delta)), 128};
    EXPECT_EQ(write(device_end.get(), report, sizeof report), ssize_t(sizeof report));
    return delta;
  };

  int sent = 0;
  for (int i = 0; i < 40; ++i) sent += turn();
  EXPECT_EQ(detents(source.on_readable(1)), sent);
  EXPECT_FALSE(source.gone());

  int queued = 0;
  for (int i = 0; i < 3; ++i) queued += turn();
  device_end.reset();  // pulled out with three reports unread
  EXPECT_EQ(detents(source.on_readable(2)), queued);
  EXPECT_TRUE(source.gone());
  EXPECT_TRUE(source.on_readable(3).empty())
      << "a vanished device reads nothing, and does not throw";
}

}  // namespace
}  // namespace hatchlight::inputd
