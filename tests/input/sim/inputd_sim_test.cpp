// hatchlight-inputd's loop against a fake renderer: full state first, then updates, and a
// full resend after the renderer goes away and comes back; device reports on connect and change.
#include <gtest/gtest.h>

#include "inputd/input_daemon.h"
#include "socket_test_support.h"

namespace hatchlight::inputd {
namespace {

using namespace std::chrono_literals;
using control::ControlServer;
using control::Update;
using control::testing_support::serve_once;
using control::testing_support::TempDir;

constexpr const char* kMapping = R"(
[input.knob0]
key = "light.azimuth"
action = "step"
step = 10.0
initial = 0.0
[input.button0]
key = "technique"
action = "cycle"
values = ["pcf", "map"]
)";

// 16 detents of knob0, 20 ms apart, and one button press in the middle.
std::string test_timeline() {
  std::string text;
  for (int i = 0; i < 16; ++i) {
    text += std::to_string(i * 0.02) + " knob0 +1\n";
    if (i == 7) text += "0.150 button0 press\n";
  }
  return text;
}

class RecordingRenderer : public control::RequestHandler {
 public:
  std::optional<control::Reply> handle(control::ClientId,
                                       const control::Request& request) override {
    if (request.command == control::Command::Devices) {
      device_reports.push_back(request.devices);
      return control::Reply::ok(request.seq);
    }
    EXPECT_EQ(request.command, control::Command::Set);
    received.push_back(request);
    EXPECT_TRUE(state.apply(request.assignments).ok());
    return control::Reply::ok(request.seq);
  }
  std::vector<control::Request> received;
  std::vector<std::vector<control::DevicePresence>> device_reports;
  control::ControlState state;
};

// Devices with no fds whose presence the test sets, as hotplug would.
class FakeDevices : public LiveInputs {
 public:
  explicit FakeDevices(std::vector<control::DevicePresence>* presence) : presence_(presence) {}
  void append_poll_fds(std::vector<pollfd>&) const override {}
  std::vector<mapping::TimedInput> service(std::span<const pollfd>, std::int64_t) override {
    return {};
  }
  std::optional<std::int64_t> next_deadline_ns() const override { return std::nullopt; }
  std::vector<control::DevicePresence> devices() const override { return *presence_; }

 private:
  std::vector<control::DevicePresence>* presence_;
};

class InputDaemonTest : public testing::Test {
 protected:
  InputDaemon make_daemon(std::unique_ptr<LiveInputs> live = nullptr) {
    auto mapping = mapping::Mapping::parse(kMapping, "test.toml");
    auto timeline = sim::parse_timeline(test_timeline(), "test.timeline");
    if (!mapping) ADD_FAILURE() << mapping.error().describe();
    if (!timeline) ADD_FAILURE() << timeline.error().describe();
    return InputDaemon(
        std::move(mapping).value(), std::move(timeline).value(),
        DaemonOptions{.socket_path = socket, .reconnect_min = 5ms, .reconnect_max = 20ms},
        std::move(live));
  }

  // Alternates daemon and server (if any) until `done` or 5 s pass.
  template <class Done>
  void run_until(InputDaemon& daemon, ControlServer* server, RecordingRenderer& renderer,
                 Done done) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (!done() && std::chrono::steady_clock::now() < deadline) {
      daemon.step(1ms);
      if (server) serve_once(*server, renderer, 1ms);
    }
    ASSERT_TRUE(done()) << "timed out";
  }

  static bool is_full_state(const control::Request& request) {
    return request.t_ns == 0 && request.assignments.size() == 2;
  }

  TempDir dir;
  std::string socket = dir.file("control.sock");
};

TEST_F(InputDaemonTest, SendsFullStateFirstThenAbsoluteUpdatesAndFinishes) {
  ControlServer server({.socket_path = socket});
  RecordingRenderer renderer;
  InputDaemon daemon = make_daemon();
  run_until(daemon, &server, renderer, [&] { return daemon.finished(); });

  ASSERT_GE(renderer.received.size(), 2u);
  EXPECT_EQ(renderer.received[0].assignments,
            (Update{{"light.azimuth", 0.0}, {"technique", std::string("pcf")}}));
  EXPECT_EQ(renderer.received[0].t_ns, 0u);
  for (std::size_t i = 1; i < renderer.received.size(); ++i) {
    const control::Request& update = renderer.received[i];
    EXPECT_GT(update.seq, renderer.received[i - 1].seq);
    EXPECT_GT(update.t_ns, 0u) << "updates carry their input's time";
    EXPECT_GE(update.t_ns, renderer.received[i - 1].t_ns);
    EXPECT_LE(update.assignments.size(), 2u);
  }
  EXPECT_EQ(renderer.state.number("light.azimuth"), 160.0);
  EXPECT_EQ(renderer.state.text("technique"), "map");
  EXPECT_EQ(daemon.rejected(), 0u);
}

TEST_F(InputDaemonTest, ReconnectsAfterRendererRestartAndResendsFullState) {
  RecordingRenderer first_renderer;
  auto server = std::make_unique<ControlServer>(control::ServerOptions{.socket_path = socket});
  InputDaemon daemon = make_daemon();
  run_until(daemon, server.get(), first_renderer,
            [&] { return first_renderer.received.size() >= 4; });

  server.reset();  // the renderer dies; inputs keep coming while it is away
  const auto away_until = std::chrono::steady_clock::now() + 80ms;
  while (std::chrono::steady_clock::now() < away_until) daemon.step(1ms);
  EXPECT_FALSE(daemon.finished());

  RecordingRenderer second_renderer;
  server = std::make_unique<ControlServer>(control::ServerOptions{.socket_path = socket});
  run_until(daemon, server.get(), second_renderer, [&] { return daemon.finished(); });

  ASSERT_FALSE(second_renderer.received.empty());
  const control::Request& first = second_renderer.received[0];
  EXPECT_TRUE(is_full_state(first)) << control::encode_request(first);
  // The full state already carries what happened while the renderer was away.
  EXPECT_GT(std::get<double>(first.assignments[0].value),
            first_renderer.state.number("light.azimuth"));
  EXPECT_GT(first.seq, first_renderer.received.back().seq);
  // Nothing is lost: the new renderer ends where the inputs say.
  EXPECT_EQ(second_renderer.state.number("light.azimuth"), 160.0);
  EXPECT_EQ(second_renderer.state.text("technique"), "map");
}

TEST_F(InputDaemonTest, StartsBeforeTheRendererAndCatchesUp) {
  InputDaemon daemon = make_daemon();
  const auto until = std::chrono::steady_clock::now() + 400ms;  // past the last event
  while (std::chrono::steady_clock::now() < until) daemon.step(1ms);
  EXPECT_FALSE(daemon.finished());  // played but not delivered

  RecordingRenderer renderer;
  ControlServer server({.socket_path = socket});
  run_until(daemon, &server, renderer, [&] { return daemon.finished(); });
  ASSERT_EQ(renderer.received.size(), 1u);
  EXPECT_EQ(renderer.received[0].assignments,
            (Update{{"light.azimuth", 160.0}, {"technique", std::string("map")}}));
}

TEST_F(InputDaemonTest, ReportsItsDevicesOnConnectAndWhenOneComesOrGoes) {
  std::vector<control::DevicePresence> presence = {{"gpio.knob0", true}, {"hid.dial", false}};
  auto server = std::make_unique<ControlServer>(control::ServerOptions{.socket_path = socket});
  RecordingRenderer renderer;
  InputDaemon daemon = make_daemon(std::make_unique<FakeDevices>(&presence));
  run_until(daemon, server.get(), renderer, [&] { return !renderer.device_reports.empty(); });
  const std::vector<control::DevicePresence> first = {
      {"gpio.knob0", true}, {"hid.dial", false}, {"sim.timeline", true}};
  EXPECT_EQ(renderer.device_reports[0], first);

  for (int i = 0; i < 20; ++i) daemon.step(1ms), serve_once(*server, renderer, 1ms);
  EXPECT_EQ(renderer.device_reports.size(), 1u) << "nothing changed, nothing re-sent";

  presence[1].connected = true;  // the dial is plugged in
  run_until(daemon, server.get(), renderer, [&] { return renderer.device_reports.size() == 2; });
  EXPECT_TRUE(renderer.device_reports[1][1].connected);

  RecordingRenderer restarted;  // a new renderer hears the list again
  server.reset();
  server = std::make_unique<ControlServer>(control::ServerOptions{.socket_path = socket});
  run_until(daemon, server.get(), restarted, [&] { return !restarted.device_reports.empty(); });
  EXPECT_EQ(restarted.device_reports[0], renderer.device_reports[1]);
}

}  // namespace
}  // namespace hatchlight::inputd
