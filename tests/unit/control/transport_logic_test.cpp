// The pure pieces under the socket code: line splitting, rate limiting, peer policy, the output
// queue and who gets a connection or screenshot slot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "control/transport/admission.h"
#include "control/transport/line_reader.h"
#include "control/transport/output_queue.h"
#include "control/transport/peer_policy.h"
#include "control/transport/rate_limiter.h"
#include "control/transport/socket_path.h"

namespace hatchlight::control {
namespace {

TEST(LineReader, SplitsAcrossFeeds) {
  LineReader reader(16);
  reader.feed("ab");
  EXPECT_FALSE(reader.next());
  reader.feed("c\nde\n\nf");
  EXPECT_EQ(reader.next()->text, "abc");
  EXPECT_EQ(reader.next()->text, "de");
  EXPECT_EQ(reader.next()->text, "");
  EXPECT_FALSE(reader.next());
  EXPECT_EQ(reader.take_rest(), "f");
}

TEST(LineReader, OverlongLineIsReportedOnceAndSkipped) {
  LineReader reader(8);
  reader.feed("1234567");  // 7 bytes + '\n' would fit
  EXPECT_FALSE(reader.next());
  reader.feed("89");  // now over the limit without a newline
  std::optional<LineReader::Line> line = reader.next();
  ASSERT_TRUE(line);
  EXPECT_TRUE(line->too_long);
  reader.feed(std::string(1000, 'x'));
  EXPECT_FALSE(reader.next());
  EXPECT_LT(reader.buffered(), 8u);
  reader.feed("yy\nok\n");
  EXPECT_EQ(reader.next()->text, "ok");
  reader.feed("12345678\n");  // 9 bytes with '\n': one over
  EXPECT_TRUE(reader.next()->too_long);
  reader.feed("1234567\n");
  EXPECT_EQ(reader.next()->text, "1234567");
}

TEST(RateLimiter, AllowsBurstThenRate) {
  RateLimiter limiter(1000.0, 10.0, 0);
  int allowed = 0;
  for (int i = 0; i < 50; ++i) allowed += limiter.allow(0);
  EXPECT_EQ(allowed, 10);
  EXPECT_FALSE(limiter.allow(500'000));   // half a token later
  EXPECT_TRUE(limiter.allow(1'000'000));  // one token per millisecond
  EXPECT_FALSE(limiter.allow(1'000'000));
  allowed = 0;
  for (int i = 0; i < 50; ++i) allowed += limiter.allow(1'000'000'000);  // refilled, capped
  EXPECT_EQ(allowed, 10);
}

// The daemon sleeps for wait_ns() and must then be allowed: it would otherwise spin or wait long.
TEST(RateLimiter, WaitIsTheTimeUntilTheNextToken) {
  RateLimiter pacer = RateLimiter::one_per(std::chrono::milliseconds(4), 0);
  EXPECT_EQ(pacer.wait_ns(0), 0u);
  ASSERT_TRUE(pacer.allow(0));
  EXPECT_NEAR(static_cast<double>(pacer.wait_ns(0)), 4e6, 1.0);
  EXPECT_NEAR(static_cast<double>(pacer.wait_ns(1'000'000)), 3e6, 1.0);
  const std::uint64_t next = 1'000'000 + pacer.wait_ns(1'000'000);
  RateLimiter early = pacer;
  EXPECT_FALSE(early.allow(next - 1'000));
  EXPECT_TRUE(pacer.allow(next + 1));
  EXPECT_EQ(pacer.wait_ns(next + 100'000'000), 0u) << "idle time is credited, up to the burst";
}

TEST(PeerPolicy, RootSelfAndGroupMembersOnly) {
  const std::vector<gid_t> groups = {20, 44};
  EXPECT_TRUE(peer_allowed({0, 0, {}}, 1000, std::nullopt));
  EXPECT_TRUE(peer_allowed({1000, 1000, {}}, 1000, std::nullopt));
  EXPECT_FALSE(peer_allowed({1001, 1001, groups}, 1000, std::nullopt));
  EXPECT_FALSE(peer_allowed({1001, 1001, groups}, 1000, gid_t{45}));
  EXPECT_TRUE(peer_allowed({1001, 1001, groups}, 1000, gid_t{44}));
  EXPECT_TRUE(peer_allowed({1001, 45, {}}, 1000, gid_t{45}));
}

TEST(PeerPolicy, OnlyRootAndTheServersOwnUidArePrivileged) {
  EXPECT_TRUE(peer_privileged(0, 1000));
  EXPECT_TRUE(peer_privileged(1000, 1000));
  EXPECT_FALSE(peer_privileged(1001, 1000));
  EXPECT_FALSE(peer_privileged(65534, 0));
}

TEST(OutputQueue, ASteadyReaderHoldsAtMostOneChunkOfWrittenReplies) {
  OutputQueue queue;
  const std::string line(100, 'r');
  std::size_t most_held = 0;
  // 10 000 replies of 101 bytes (1 MB), of which the reader takes 100 bytes after each: it
  // falls behind slowly and never catches up, so the queue never drains; it must still free
  // what was written.
  for (int i = 0; i < 10000; ++i) {
    queue.append_line(line);
    queue.consume(std::min<std::size_t>(100, queue.front().size()));
    most_held = std::max(most_held, queue.held_bytes());
  }
  EXPECT_GT(queue.line_bytes(), 0u);
  EXPECT_LE(most_held, kOutputChunkBytes + 2 * 10000);  // a chunk plus the unsent tail
  while (!queue.empty()) queue.consume(queue.front().size());
  EXPECT_EQ(queue.held_bytes(), 0u);
  EXPECT_EQ(queue.line_bytes(), 0u);
}

TEST(OutputQueue, WritesEverythingInOrderAcrossChunks) {
  OutputQueue queue;
  std::string expected;
  const std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\n', 0};
  for (int i = 0; i < 2000; ++i) {
    const std::string line = "ok " + std::to_string(i) + " " + std::string(i % 97, 'x');
    queue.append_line(line);
    expected += line + "\n";
    if (i % 500 == 0) {
      queue.append_payload("png " + std::to_string(i) + " 6", png);
      expected += "png " + std::to_string(i) + " 6\n" + std::string(png.begin(), png.end());
    }
  }
  std::string written;
  for (std::size_t step = 1; !queue.empty(); step = step * 3 % 7919 + 1) {
    const std::string_view front = queue.front();
    const std::size_t n = std::min(step, front.size());
    written.append(front.substr(0, n));
    queue.consume(n);
  }
  EXPECT_EQ(written, expected);
}

TEST(OutputQueue, CountsLinesAndPayloadsApart) {
  OutputQueue queue;
  queue.append_line("ok 1");  // 5 bytes with '\n'
  const std::vector<std::uint8_t> png(1000, 7);
  queue.append_payload("png 2 1000", png);  // 11 + 1000
  queue.append_line("ok 3");
  EXPECT_EQ(queue.line_bytes(), 10u);
  EXPECT_EQ(queue.payload_bytes(), 1011u);
  queue.consume(5 + 500);
  EXPECT_EQ(queue.line_bytes(), 5u);
  EXPECT_EQ(queue.payload_bytes(), 511u);
  queue.consume(511);
  EXPECT_EQ(queue.payload_bytes(), 0u);
  queue.clear();
  EXPECT_TRUE(queue.empty());
  EXPECT_EQ(queue.held_bytes(), 0u);
}

TEST(OutputQueue, KnowsWhenAReplyIsHalfWritten) {
  OutputQueue queue;
  EXPECT_TRUE(queue.at_message_boundary());
  queue.append_line("ok 1");
  queue.append_line("ok 2");
  queue.consume(2);  // "ok"
  EXPECT_FALSE(queue.at_message_boundary());
  queue.consume(3);  // " 1\n"
  EXPECT_TRUE(queue.at_message_boundary());
  queue.consume(5);
  const std::vector<std::uint8_t> png(10, '\n');  // payload bytes that look like line ends
  queue.append_payload("png 3 10", png);
  queue.consume(12);
  EXPECT_FALSE(queue.at_message_boundary());
  queue.consume(7);
  EXPECT_TRUE(queue.at_message_boundary());
}

TEST(Admission, BelowTheCapEveryoneIsAdmitted) {
  const std::vector<ConnectionSlot> slots = {{1, false, 10}, {2, true, 5}};
  const SlotDecision decision = decide_slot(slots, 3, false);
  EXPECT_TRUE(decision.admit);
  EXPECT_FALSE(decision.drop);
}

TEST(Admission, FullServerRefusesTheUnprivileged) {
  const std::vector<ConnectionSlot> slots = {{1, false, 10}, {2, false, 5}};
  const SlotDecision decision = decide_slot(slots, 2, false);
  EXPECT_FALSE(decision.admit);
  EXPECT_FALSE(decision.drop);
}

TEST(Admission, APrivilegedNewcomerTakesTheLongestIdleUnprivilegedSlot) {
  // Client 3 is privileged and idlest: it keeps its slot; of the others 4 is idlest.
  const std::vector<ConnectionSlot> slots = {
      {1, false, 50}, {3, true, 1}, {4, false, 20}, {5, false, 30}};
  const SlotDecision decision = decide_slot(slots, 4, true);
  EXPECT_TRUE(decision.admit);
  EXPECT_EQ(decision.drop, ClientId{4});
}

TEST(Admission, APrivilegedNewcomerIsRefusedWhenEveryoneIsPrivileged) {
  const std::vector<ConnectionSlot> slots = {{1, true, 50}, {2, true, 20}};
  const SlotDecision decision = decide_slot(slots, 2, true);
  EXPECT_FALSE(decision.admit);
  EXPECT_FALSE(decision.drop);
}

TEST(Admission, IdleClientsAreThoseSilentForTheTimeout) {
  const std::uint64_t timeout = 30'000'000'000;
  const std::vector<ConnectionSlot> slots = {
      {1, false, 0}, {2, true, 5'000'000'000}, {3, false, 40'000'000'000}, {4, true, 10}};
  EXPECT_EQ(idle_clients(slots, 35'000'000'000, timeout), (std::vector<ClientId>{1, 2, 4}));
  EXPECT_EQ(idle_clients(slots, 29'999'999'999, timeout), (std::vector<ClientId>{}));
  EXPECT_EQ(idle_clients(slots, 30'000'000'000, timeout), (std::vector<ClientId>{1}));
  // The next to idle out, and when.
  EXPECT_EQ(ns_until_next_idle(slots, 20'000'000'000, timeout), 10'000'000'000u);
  EXPECT_EQ(ns_until_next_idle(slots, 31'000'000'000, timeout), 0u);
  EXPECT_FALSE(ns_until_next_idle({}, 0, timeout));
}

TEST(Admission, ScreenshotsOnePerConnectionAndFewInAll) {
  EXPECT_FALSE(screenshot_refusal(std::nullopt, 3, 4));
  std::optional<Error> own = screenshot_refusal(std::uint64_t{17}, 1, 4);
  ASSERT_TRUE(own);
  EXPECT_EQ(own->field, "screenshot");
  EXPECT_NE(own->message.find("seq 17 is in flight"), std::string::npos) << own->message;
  std::optional<Error> busy = screenshot_refusal(std::nullopt, 4, 4);
  ASSERT_TRUE(busy);
  EXPECT_EQ(busy->field, "screenshot");
  EXPECT_TRUE(busy->message.starts_with("busy: 4 screenshots in flight")) << busy->message;
}

TEST(SocketPath, EnvironmentOverridesDefault) {
  unsetenv("HATCHLIGHT_SOCKET");
  EXPECT_EQ(default_socket_path(), "/run/hatchlight/control.sock");
  setenv("HATCHLIGHT_SOCKET", "/tmp/x.sock", 1);
  EXPECT_EQ(default_socket_path(), "/tmp/x.sock");
  unsetenv("HATCHLIGHT_SOCKET");
}

}  // namespace
}  // namespace hatchlight::control
