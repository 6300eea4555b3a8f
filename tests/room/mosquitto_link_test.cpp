// MosquittoLink against a real, private broker (mosquitto on a free loopback port, its own
// config in a temp dir): bounded queues while the broker is away, reconnect and resubscribe
// after a restart, oversized payloads cut short. Skipped when no mosquitto binary is installed.
#include "control/room/mosquitto_link.h"

#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/util/monotonic_clock.h"
#include "private_broker.h"

namespace hatchlight::control::room {
namespace {

LinkSettings settings_for(int port, const std::string& client_id) {
  LinkSettings settings;
  settings.host = "127.0.0.1";
  settings.port = port;
  settings.client_id = client_id;
  settings.reconnect_max = std::chrono::milliseconds(500);
  return settings;
}

// Runs every link's loop turn until `done` or the patience runs out; collects what arrives.
bool pump(const std::vector<MosquittoLink*>& links, std::vector<InboundMessage>& received,
          const std::function<bool()>& done) {
  const std::uint64_t deadline = monotonic_ns() + kPatienceNs;
  while (!done()) {
    if (monotonic_ns() > deadline) return false;
    std::vector<pollfd> fds;
    for (MosquittoLink* link : links) link->append_poll_fds(fds);
    poll(fds.data(), fds.size(), 20);
    for (MosquittoLink* link : links) {
      for (InboundMessage& message : link->service(fds)) received.push_back(std::move(message));
    }
  }
  return true;
}

class MosquittoLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!broker_.available()) GTEST_SKIP() << "no mosquitto binary (Debian package mosquitto)";
  }
  PrivateBroker broker_;
  const std::string topic_ = "test/hatchlight/link/control";
};

// 100 000 updates while the broker is away: one waits, the newest; the broker gets only it.
TEST_F(MosquittoLinkTest, OnlyTheNewestPayloadWaitsWhileTheBrokerIsAway) {
  MosquittoLink publisher(settings_for(broker_.port(), "test-publisher"));
  std::vector<InboundMessage> received;
  constexpr int kUpdates = 100'000;
  for (int i = 0; i < kUpdates; ++i)
    publisher.publish_retained(topic_, "state-" + std::to_string(i));
  EXPECT_FALSE(publisher.idle());
  EXPECT_FALSE(publisher.connected());
  broker_.start();
  LinkSettings subscriber_settings = settings_for(broker_.port(), "test-subscriber");
  subscriber_settings.subscriptions = {topic_};
  MosquittoLink subscriber(subscriber_settings);
  const std::string newest = "state-" + std::to_string(kUpdates - 1);
  ASSERT_TRUE(pump({&publisher, &subscriber}, received, [&] {
    return publisher.idle() && !received.empty() && received.back().payload == newest;
  })) << "the newest state never arrived";
  // Anything older would have arrived before the newest (one topic, one publisher: in order).
  ASSERT_EQ(received.size(), 1u) << received.front().payload;
  EXPECT_EQ(received[0].topic, topic_);
}

TEST_F(MosquittoLinkTest, ReconnectsAndResubscribesAfterTheBrokerRestarts) {
  broker_.start();
  MosquittoLink publisher(settings_for(broker_.port(), "test-publisher"));
  LinkSettings subscriber_settings = settings_for(broker_.port(), "test-subscriber");
  subscriber_settings.subscriptions = {topic_};
  MosquittoLink subscriber(subscriber_settings);
  std::vector<InboundMessage> received;
  ASSERT_TRUE(pump({&publisher, &subscriber}, received,
                   [&] { return publisher.connected() && subscriber.connected(); }));
  broker_.stop();
  ASSERT_TRUE(pump({&publisher, &subscriber}, received,
                   [&] { return !publisher.connected() && !subscriber.connected(); }));
  EXPECT_STREQ(subscriber.state_name(), "retrying");
  broker_.start();
  ASSERT_TRUE(pump({&publisher, &subscriber}, received, [&] {
    return publisher.connected() && subscriber.connected();
  })) << "no reconnect after the broker came back";
  EXPECT_GE(subscriber.reconnects(), 1u);
  publisher.publish_retained(topic_, "after-restart");
  ASSERT_TRUE(pump({&publisher, &subscriber}, received, [&] {
    return !received.empty() && received.back().payload == "after-restart";
  })) << "the subscription was not restored";
}

TEST_F(MosquittoLinkTest, OversizedPayloadIsCutShortOnArrival) {
  broker_.start();
  LinkSettings subscriber_settings = settings_for(broker_.port(), "test-subscriber");
  subscriber_settings.subscriptions = {topic_};
  subscriber_settings.max_payload_bytes = 100;
  MosquittoLink subscriber(subscriber_settings);
  MosquittoLink publisher(settings_for(broker_.port(), "test-publisher"));
  std::vector<InboundMessage> received;
  ASSERT_TRUE(pump({&publisher, &subscriber}, received, [&] { return subscriber.connected(); }));
  publisher.publish_retained(topic_, std::string(100'000, 'x'));
  ASSERT_TRUE(pump({&publisher, &subscriber}, received, [&] { return !received.empty(); }));
  EXPECT_EQ(received[0].payload.size(), 101u);
  EXPECT_EQ(received[0].payload_bytes, 100'000u);
}

}  // namespace
}  // namespace hatchlight::control::room
