// The daemon's per-key coalescing, without sockets: what a set carries, which time it has, and
// which keys go again after the renderer's answer.
#include "inputd/update_coalescer.h"

#include <gtest/gtest.h>

namespace hatchlight::inputd {
namespace {

using control::Update;

const Update kState = {{"light.azimuth", 40.0}, {"light.elevation", 20.0}, {"technique", "map"}};

TEST(UpdateCoalescer, ManyChangesOfAKeyGoAsItsCurrentValueOnce) {
  UpdateCoalescer pending;
  EXPECT_FALSE(pending.pending());
  pending.changed({{"technique", "pcf"}}, 300);
  for (int i = 0; i < 1000; ++i) pending.changed({{"light.azimuth", double(i)}}, 500 + i);
  pending.changed({}, 100);  // an input that changed nothing does not age the set
  ASSERT_TRUE(pending.pending());
  const UpdateCoalescer::Set set = pending.take(kState, 7);
  // The state's values (the mapping's, current), in the state's order, whatever came first.
  EXPECT_EQ(set.assignments, (Update{{"light.azimuth", 40.0}, {"technique", "map"}}));
  EXPECT_EQ(set.t_ns, 300u) << "the oldest input's time";
  EXPECT_FALSE(pending.pending());
}

TEST(UpdateCoalescer, TheFullStateHasNoInputTimeUntilAnInputJoinsIt) {
  UpdateCoalescer pending;
  pending.changed(kState, 0);
  EXPECT_EQ(pending.take(kState, 1).t_ns, 0u);
  pending.changed(kState, 0);
  pending.changed({{"technique", "pcf"}}, 900);
  EXPECT_EQ(pending.take(kState, 2).t_ns, 900u);
}

TEST(UpdateCoalescer, ASetRefusedForRateGoesAgainInsideTheNext) {
  UpdateCoalescer pending;
  pending.changed({{"light.azimuth", 1.0}}, 10);
  (void)pending.take(kState, 1);
  pending.changed({{"technique", "pcf"}}, 20);
  (void)pending.take(kState, 2);
  pending.changed({{"light.elevation", 5.0}}, 30);
  pending.answered(1, /*resend=*/true);
  pending.answered(2, /*resend=*/false);
  const UpdateCoalescer::Set next = pending.take(kState, 3);
  EXPECT_EQ(next.assignments, (Update{{"light.azimuth", 40.0}, {"light.elevation", 20.0}}))
      << "seq 1's key again, with its current value; seq 2 was answered";
  EXPECT_EQ(next.t_ns, 10u) << "the refused input is still the oldest";
}

TEST(UpdateCoalescer, OtherRefusalsAndLaterAnswersAreNotResent) {
  UpdateCoalescer pending;
  pending.changed({{"light.azimuth", 1.0}}, 10);
  (void)pending.take(kState, 1);
  pending.changed({{"technique", "pcf"}}, 20);
  (void)pending.take(kState, 2);
  pending.answered(2, /*resend=*/false);  // in order: seq 1 will hear nothing more
  pending.answered(1, /*resend=*/true);   // so a late word about it changes nothing
  EXPECT_FALSE(pending.pending());
  pending.answered(3, /*resend=*/true);  // not a set of ours
  EXPECT_FALSE(pending.pending());
}

TEST(UpdateCoalescer, ClearForgetsPendingAndUnanswered) {
  UpdateCoalescer pending;
  pending.changed({{"light.azimuth", 1.0}}, 10);
  (void)pending.take(kState, 1);
  pending.changed({{"technique", "pcf"}}, 20);
  pending.clear();
  EXPECT_FALSE(pending.pending());
  pending.answered(1, /*resend=*/true);
  EXPECT_FALSE(pending.pending());
}

}  // namespace
}  // namespace hatchlight::inputd
