// The pure pieces under the socket code: line splitting, rate limiting, peer policy.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "control/transport/line_reader.h"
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

TEST(SocketPath, EnvironmentOverridesDefault) {
  unsetenv("HATCHLIGHT_SOCKET");
  EXPECT_EQ(default_socket_path(), "/run/hatchlight/control.sock");
  setenv("HATCHLIGHT_SOCKET", "/tmp/x.sock", 1);
  EXPECT_EQ(default_socket_path(), "/tmp/x.sock");
  unsetenv("HATCHLIGHT_SOCKET");
}

}  // namespace
}  // namespace hatchlight::control
