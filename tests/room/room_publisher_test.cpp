// The daemon's room publisher against a real, private broker: a burst of states far faster
// than its pace reaches the room as a few paced states, the last of them the burst's final one.
// Skipped when no mosquitto binary is installed.
#include "inputd/room_publisher.h"

#include <gtest/gtest.h>

#include "control/room/room_payload.h"
#include "control/room/room_topics.h"
#include "control/util/monotonic_clock.h"
#include "private_broker.h"

namespace hatchlight::inputd {
namespace {

namespace room = control::room;
using control::monotonic_ns;

TEST(RoomPublisher, ABurstIsPacedAndEndsInItsFinalState) {
  room::PrivateBroker broker;
  if (!broker.available()) GTEST_SKIP() << "no mosquitto binary (Debian package mosquitto)";
  broker.start();
  room::MqttSettings settings;
  settings.enabled = true;
  settings.host = "127.0.0.1";
  settings.port = broker.port();
  settings.exhibit = "gallery";
  settings.name = "dial";
  settings.reconnect_max_s = 0.5;
  room::LinkSettings listening = room::link_settings_for(settings, "test-subscriber");
  listening.subscriptions = {room::control_topic(settings.prefix, settings.exhibit)};
  room::MosquittoLink subscriber(listening);
  RoomPublisher publisher(settings);

  std::vector<control::Update> received;
  const auto turn = [&](int wait_ms) {
    std::vector<pollfd> fds;
    publisher.append_poll_fds(fds);
    subscriber.append_poll_fds(fds);
    poll(fds.data(), fds.size(), wait_ms);
    publisher.service(fds);
    for (const room::InboundMessage& message : subscriber.service(fds)) {
      auto parsed = room::parse_control_payload(message.payload);
      ASSERT_TRUE(parsed.ok()) << message.payload;
      received.push_back(parsed.value().request.assignments);
    }
  };
  const auto pump_until = [&](auto done) {
    const std::uint64_t deadline = monotonic_ns() + room::kPatienceNs;
    while (!done() && monotonic_ns() < deadline) turn(5);
    return done();
  };
  ASSERT_TRUE(pump_until([&] { return subscriber.connected(); }));
  publisher.publish_state({{"light.azimuth", 0.0}}, 0);
  ASSERT_TRUE(pump_until([&] { return publisher.idle() && !received.empty(); }));
  received.clear();

  // A new state every loop turn for 300 ms: thousands of them.
  int states = 0;
  const std::uint64_t burst_ns = 300'000'000;
  const std::uint64_t start = monotonic_ns();
  while (monotonic_ns() - start < burst_ns) {
    ++states;
    publisher.publish_state({{"light.azimuth", double(states % 360)}}, monotonic_ns());
    turn(0);
  }
  const control::Update final_state = {{"light.azimuth", double(states % 360)}};
  ASSERT_TRUE(pump_until([&] {
    return publisher.idle() && !received.empty() && received.back() == final_state;
  })) << "the final state never reached the room";
  const std::uint64_t elapsed_ns = monotonic_ns() - start;
  std::printf("%d states in 300 ms: %zu published\n", states, received.size());
  EXPECT_GT(states, 1000);
  // At most one per kMinRoomPublishInterval, and one at once when the burst began.
  const auto interval_ns =
      static_cast<std::uint64_t>(std::chrono::nanoseconds(kMinRoomPublishInterval).count());
  EXPECT_LE(received.size(), elapsed_ns / interval_ns + 1);
  EXPECT_GE(received.size(), 2u);
}

}  // namespace
}  // namespace hatchlight::inputd
