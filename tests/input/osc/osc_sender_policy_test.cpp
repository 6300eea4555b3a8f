// Only allowed senders, each within its own rate; refusals say so once per run.
#include <gtest/gtest.h>

#include "osc/osc_sender_policy.h"

namespace hatchlight::osc {
namespace {

using Verdict = OscSenderPolicy::Verdict;
constexpr std::uint64_t kSecondNs = 1'000'000'000;

TEST(OscSenderPolicy, StrangersAreRefusedAndLoggedOnce) {
  OscSenderPolicy policy({"127.0.0.1"});
  EXPECT_EQ(policy.admit("127.0.0.1", 0).verdict, Verdict::Admit);
  const OscSenderPolicy::Decision first = policy.admit("10.0.0.9", 0);
  EXPECT_EQ(first.verdict, Verdict::NotAllowed);
  EXPECT_TRUE(first.first_of_run);
  EXPECT_FALSE(policy.admit("10.0.0.9", 1).first_of_run);
}

TEST(OscSenderPolicy, LoggingStrangersIsBounded) {
  OscSenderPolicy policy({"127.0.0.1"});
  std::size_t logged = 0;
  for (int i = 0; i < 1000; ++i) {
    logged += policy.admit("10.0." + std::to_string(i / 256) + "." + std::to_string(i % 256), 0)
                  .first_of_run;
  }
  EXPECT_EQ(logged, kMaxLoggedStrangers);
}

TEST(OscSenderPolicy, EachSenderHasItsOwnRate) {
  OscSenderPolicy policy({"127.0.0.1", "::1"});
  const auto burst = static_cast<int>(kOscBurstMessages);
  for (int i = 0; i < burst; ++i) ASSERT_EQ(policy.admit("127.0.0.1", 0).verdict, Verdict::Admit);
  const OscSenderPolicy::Decision over = policy.admit("127.0.0.1", 0);
  EXPECT_EQ(over.verdict, Verdict::OverRate);
  EXPECT_TRUE(over.first_of_run);
  EXPECT_FALSE(policy.admit("127.0.0.1", 0).first_of_run);
  // Another sender is not held back by the first one's flood.
  EXPECT_EQ(policy.admit("::1", 0).verdict, Verdict::Admit);
  // A second later the first has its rate's worth again, and a new run of refusals is logged.
  const auto per_second = static_cast<int>(kOscMessagesPerSecond);
  int admitted = 0;
  int logged = 0;
  for (int i = 0; i < per_second + 10; ++i) {
    const OscSenderPolicy::Decision decision = policy.admit("127.0.0.1", kSecondNs);
    admitted += decision.verdict == Verdict::Admit;
    logged += decision.first_of_run;
  }
  EXPECT_EQ(admitted, std::min(per_second, burst));
  EXPECT_EQ(logged, 1);
  EXPECT_EQ(policy.admit("127.0.0.1", 2 * kSecondNs).verdict, Verdict::Admit);
}

}  // namespace
}  // namespace hatchlight::osc
