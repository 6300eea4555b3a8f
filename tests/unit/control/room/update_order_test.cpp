#include "control/room/update_order.h"

#include <gtest/gtest.h>

namespace hatchlight::control::room {
namespace {

const Update kAzimuthAndTechnique = {{"light.azimuth", 90.0}, {"technique", std::string("map")}};
constexpr bool kLive = false;
constexpr bool kRetained = true;

UpdateStamp stamp(std::uint64_t session, std::uint64_t seq, std::string origin = "dial") {
  return {std::move(origin), session, seq};
}

TEST(UpdateOrder, AppliesNewUpdatesAndDropsDuplicates) {
  UpdateOrder order;
  EXPECT_EQ(order.accept(stamp(7, 1), kLive, kAzimuthAndTechnique).verdict, Verdict::Apply);
  EXPECT_EQ(order.accept(stamp(7, 2), kLive, kAzimuthAndTechnique).verdict, Verdict::Apply);
  EXPECT_EQ(order.accept(stamp(7, 2), kLive, kAzimuthAndTechnique).verdict,
            Verdict::Stale);  // QoS 1 duplicate
  EXPECT_EQ(order.accept(stamp(7, 1), kLive, kAzimuthAndTechnique).verdict,
            Verdict::Stale);  // older
}

// The broker hands out its retained copy again on every reconnect: seen already, so dropped,
// and a local change made meanwhile stays.
TEST(UpdateOrder, RedeliveredRetainedCopyNeverUndoesALocalChange) {
  UpdateOrder order;
  ASSERT_EQ(order.accept(stamp(7, 5), kLive, kAzimuthAndTechnique).verdict, Verdict::Apply);
  order.local_change({"light.azimuth"});
  EXPECT_EQ(order.accept(stamp(7, 5), kRetained, kAzimuthAndTechnique).verdict, Verdict::Stale);
}

// A retained update the kiosk has not seen (published while it was away) may predate the local
// change: the locally changed keys stay, the others follow the room.
TEST(UpdateOrder, UnseenRetainedUpdateKeepsLocallyChangedKeys) {
  UpdateOrder order;
  order.local_change({"light.azimuth"});
  OrderDecision decision = order.accept(stamp(7, 9), kRetained, kAzimuthAndTechnique);
  EXPECT_EQ(decision.verdict, Verdict::Apply);
  ASSERT_EQ(decision.to_apply.size(), 1u);
  EXPECT_EQ(decision.to_apply[0].key, "technique");
  EXPECT_EQ(decision.kept_local, std::vector<std::string>{"light.azimuth"});
  // Only locally changed keys: nothing to apply, but the update counts as seen.
  order.local_change({"technique"});
  EXPECT_EQ(order.accept(stamp(7, 10), kRetained, {{"technique", std::string("pcf")}}).verdict,
            Verdict::KeptLocal);
  EXPECT_EQ(order.accept(stamp(7, 10), kLive, {{"technique", std::string("pcf")}}).verdict,
            Verdict::Stale);
}

// A live update is news: it overrides the local change, and the key follows the room again.
TEST(UpdateOrder, LiveUpdateOverridesALocalChangeAndClearsIt) {
  UpdateOrder order;
  order.local_change({"light.azimuth", "technique"});
  OrderDecision decision = order.accept(stamp(7, 1), kLive, {{"light.azimuth", 10.0}});
  EXPECT_EQ(decision.to_apply.size(), 1u);
  EXPECT_TRUE(decision.kept_local.empty());
  EXPECT_EQ(order.local_keys(), 1u);  // technique is still local
  EXPECT_EQ(order.accept(stamp(7, 2), kRetained, kAzimuthAndTechnique).to_apply.size(), 1u);
}

// A restarted sender starts again at seq 1 with a new session: followed at once.
TEST(UpdateOrder, RestartedSenderWithNewSessionIsFollowed) {
  UpdateOrder order;
  ASSERT_EQ(order.accept(stamp(7, 5000), kLive, kAzimuthAndTechnique).verdict, Verdict::Apply);
  EXPECT_EQ(order.accept(stamp(8, 1), kLive, kAzimuthAndTechnique).verdict, Verdict::Apply);
  EXPECT_EQ(order.accept(stamp(8, 1), kRetained, kAzimuthAndTechnique).verdict, Verdict::Stale);
}

TEST(UpdateOrder, SendersAreTrackedApartAndMemoryIsBounded) {
  UpdateOrder order;
  ASSERT_EQ(order.accept(stamp(1, 3, "dial"), kLive, kAzimuthAndTechnique).verdict, Verdict::Apply);
  EXPECT_EQ(order.accept(stamp(1, 1, "wall"), kLive, kAzimuthAndTechnique).verdict, Verdict::Apply);
  for (int i = 0; i < 100; ++i) {
    (void)order.accept(stamp(1, 1, "sender" + std::to_string(i)), kLive, kAzimuthAndTechnique);
  }
  EXPECT_EQ(order.origins_remembered(), UpdateOrder::kMaxOrigins);
  for (int i = 0; i < 1000; ++i) order.local_change({"light.azimuth"});
  EXPECT_EQ(order.local_keys(), 1u);
}

}  // namespace
}  // namespace hatchlight::control::room
