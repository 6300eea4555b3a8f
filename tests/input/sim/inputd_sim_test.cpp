// hatchlight-inputd's loop against a fake renderer: full state first, then updates, and a
// full resend after the renderer goes away and comes back; device reports on connect and change
// and as a heartbeat; a burst far faster than the renderer's rate limit ends in its final
// state; a renderer that refuses the connection is retried with back-off, its reason said once.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "control/transport/unix_address.h"
#include "control/util/unique_fd.h"
#include "inputd/input_daemon.h"
#include "inputd_test_fixture.h"
#include "socket_test_support.h"

namespace hatchlight::inputd {
namespace {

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

const std::vector<std::string> kDrivenKeys = {"light.azimuth", "technique"};

// `steps` detents of knob0 at `per_second`, and a press of button0 every 1000th step.
std::string burst_timeline(int steps, double per_second) {
  std::string text;
  text.reserve(static_cast<std::size_t>(steps) * 24);
  for (int i = 0; i < steps; ++i) {
    const std::string at = fmt::format("{:.6f}", i / per_second);
    text += at + " knob0 +1\n";
    if (i % 1000 == 500) text += at + " button0 press\n";
  }
  return text;
}

// Where the mapping itself says `timeline_text` ends: every event applied, nothing sent.
Update final_state(const std::string& timeline_text) {
  auto mapping = mapping::Mapping::parse(kMapping, "test.toml");
  auto timeline = sim::parse_timeline(timeline_text, "test.timeline");
  EXPECT_TRUE(mapping.ok() && timeline.ok());
  for (const sim::TimelineEvent& event : timeline.value().events) {
    (void)mapping.value().apply(event.event);
  }
  return mapping.value().full_state();
}

// The attack: 60 000 steps at 20 000 a second, 20 times the renderer's rate limit. The
// renderer ends exactly where the timeline does, nothing is refused, and far fewer sets went.
TEST_F(InputDaemonTest, ABurstFasterThanTheRateLimitEndsInItsFinalState) {
  const std::string timeline = burst_timeline(60'000, 20'000.0);
  const Update expected = final_state(timeline);
  // 600 000 degrees in steps of 10 wrap to 240; 60 presses cycle back to pcf.
  ASSERT_EQ(expected, (Update{{"light.azimuth", 240.0}, {"technique", std::string("pcf")}}));
  ControlServer server({.socket_path = socket});  // the renderer's own limits
  RecordingRenderer renderer;
  // The renderer on its own thread, the daemon stepping as `hatchlight-inputd run` does: it
  // wakes for every reply, which is what made the unpaced daemon flood the renderer.
  std::atomic<bool> stop{false};
  std::thread serving([&] {
    while (!stop) serve_once(server, renderer, 1ms);
  });
  InputDaemon daemon = make_daemon(options(), timeline);
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (!daemon.finished() && std::chrono::steady_clock::now() < deadline) daemon.step(200ms);
  stop = true;
  serving.join();

  ASSERT_TRUE(daemon.finished());
  EXPECT_EQ(renderer.state.values(kDrivenKeys), expected);
  EXPECT_EQ(daemon.rejected(), 0u) << "hatchlight-inputd would exit 1";
  EXPECT_EQ(daemon.rate_limited(), 0u) << "paced under the limit, nothing was refused";
  // 3 s at one set per 4 ms is at most 750 sets (plus one per poll wake-up's rounding).
  EXPECT_LT(renderer.received.size(), 1500u);
  std::printf("60000 steps at 20000/s: %zu sets\n", renderer.received.size());
}

// Against a renderer that allows far less than the daemon's pace, sets are refused for rate;
// their keys go again inside the next set, so the state still ends where the inputs say.
TEST_F(InputDaemonTest, SetsRefusedForRateGoAgainInsideTheNext) {
  const std::string timeline = burst_timeline(2'000, 20'000.0);
  ControlServer server({.socket_path = socket, .rate_per_second = 60.0, .rate_burst = 3.0});
  RecordingRenderer renderer;
  InputDaemon daemon = make_daemon(options(), timeline);
  run_until(
      daemon, &server, renderer, [&] { return daemon.finished(); }, 20s);

  EXPECT_GT(daemon.rate_limited(), 0u) << "the test did not meet the rate limit";
  EXPECT_EQ(daemon.rejected(), 0u);
  EXPECT_EQ(renderer.state.values(kDrivenKeys), final_state(timeline));
  ASSERT_FALSE(renderer.device_reports.empty()) << "a refused devices report goes again too";
}

// Silent for the heartbeat's interval, the daemon sends its devices report again (and nothing
// else), so a renderer that drops idle clients keeps it.
TEST_F(InputDaemonTest, SendsItsDevicesReportAsAHeartbeatWhenSilent) {
  ControlServer server({.socket_path = socket});
  RecordingRenderer renderer;
  DaemonOptions heartbeat = options();
  heartbeat.heartbeat = 50ms;
  InputDaemon daemon = make_daemon(heartbeat, "0.0 knob0 +1\n");
  run_until(daemon, &server, renderer, [&] { return daemon.finished(); });
  const std::size_t sets = renderer.received.size();
  const std::size_t reports = renderer.device_reports.size();
  const auto start = std::chrono::steady_clock::now();
  run_until(daemon, &server, renderer,
            [&] { return std::chrono::steady_clock::now() - start >= 500ms; });
  const std::size_t heartbeats = renderer.device_reports.size() - reports;
  EXPECT_GE(heartbeats, 3u);   // ~10 in 500 ms; a loaded machine wakes late, never early
  EXPECT_LE(heartbeats, 11u);  // never more often than the interval
  EXPECT_EQ(renderer.received.size(), sets) << "a heartbeat carries no set";
  EXPECT_EQ(renderer.device_reports.back(), renderer.device_reports.front());
}

// The renderer's display is off (closed hours): the daemon sends nothing the timeline or its
// devices give, and the timeline waits; told `ok 0 power=on`, it goes on where it stopped and
// ends in the timeline's whole final state.
TEST_F(InputDaemonTest, StaysQuietWhileTheDisplayIsOffAndGoesOnWhereItStopped) {
  ControlServer server({.socket_path = socket});
  RecordingRenderer renderer;
  renderer.power = "off";
  std::vector<control::DevicePresence> presence{{"gpio.knob0", true}};
  auto devices = std::make_unique<FakeDevices>(&presence);
  FakeDevices* fake = devices.get();
  // test_timeline() 0.2 s later, so the renderer's first answer comes before its first event.
  std::string timeline;
  for (int i = 0; i < 16; ++i) {
    timeline += std::to_string(0.2 + i * 0.02) + " knob0 +1\n";
    if (i == 7) timeline += "0.350 button0 press\n";
  }
  InputDaemon daemon = make_daemon(options(), timeline, std::move(devices));
  run_until(daemon, &server, renderer, [&] { return !fake->quiet_calls.empty(); });
  const auto start = std::chrono::steady_clock::now();
  run_until(daemon, &server, renderer,
            [&] { return std::chrono::steady_clock::now() - start >= 500ms; });
  // The full state only: the timeline (0.2 to 0.5 s) did not play while the display was off.
  ASSERT_EQ(renderer.received.size(), 1u);
  EXPECT_TRUE(is_full_state(renderer.received[0]));
  EXPECT_FALSE(daemon.finished());
  EXPECT_EQ(fake->quiet_calls, std::vector<bool>{true});

  renderer.power = "on";
  server.send_reply(renderer.client, control::Reply::ok(0, {{"power", "on"}}));
  run_until(daemon, &server, renderer, [&] { return daemon.finished(); });
  EXPECT_EQ(fake->quiet_calls, (std::vector<bool>{true, false}));
  EXPECT_EQ(renderer.state.number("light.azimuth"), 160.0);  // all 16 detents, none lost
  EXPECT_EQ(renderer.state.text("technique"), "map");
  EXPECT_EQ(daemon.rejected(), 0u);
}

// A listener that refuses every connection the way the renderer does when its slots are full:
// it reads what the client sent, writes `error 0 FIELD MESSAGE` and closes.
class RefusingListener {
 public:
  explicit RefusingListener(const std::string& path) : path_(path) {
    const auto address = control::unix_address(path);
    listener_ = control::UniqueFd(socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0));
    if (bind(listener_.get(), reinterpret_cast<const sockaddr*>(&address.value()),
             sizeof address.value()) != 0 ||
        listen(listener_.get(), 8) != 0) {
      ADD_FAILURE() << "cannot listen on " << path;
    }
  }
  ~RefusingListener() { unlink(path_.c_str()); }

  // Refuses what has arrived within `wait`.
  void serve(std::chrono::milliseconds wait) {
    pollfd entry{listener_.get(), POLLIN, 0};
    if (poll(&entry, 1, static_cast<int>(wait.count())) <= 0) return;
    for (;;) {
      control::UniqueFd client(accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK));
      if (!client.valid()) return;
      ++accepted;
      char buffer[8192];
      while (recv(client.get(), buffer, sizeof buffer, 0) > 0) {
      }
      const std::string line = "error 0 " + reason + "\n";
      (void)send(client.get(), line.data(), line.size(), MSG_NOSIGNAL);
    }
  }

  std::string reason = "clients too many clients";
  int accepted = 0;

 private:
  std::string path_;
  control::UniqueFd listener_;
};

class CapturedLog {
 public:
  CapturedLog() : previous_(spdlog::default_logger()) {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(text_);
    sink->set_pattern("%l %v");
    auto logger = std::make_shared<spdlog::logger>("test", sink);
    logger->set_level(spdlog::level::debug);
    spdlog::set_default_logger(logger);
  }
  ~CapturedLog() { spdlog::set_default_logger(previous_); }
  // Lines of the log that contain `text`.
  int count(const std::string& text) const {
    int n = 0;
    std::istringstream lines(text_.str());
    for (std::string line; std::getline(lines, line);) n += line.find(text) != std::string::npos;
    return n;
  }
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::shared_ptr<spdlog::logger> previous_;
};

// Refused, the daemon backs off (here 20 ms doubling to 80 ms) instead of reconnecting at once,
// warns once per reason, and connects normally when the renderer takes it.
TEST_F(InputDaemonTest, BacksOffWhenTheRendererRefusesAndSaysWhyOnce) {
  CapturedLog log;
  DaemonOptions backoff = options();
  backoff.refusal_backoff_min = 20ms;
  backoff.refusal_backoff_max = 80ms;
  InputDaemon daemon = make_daemon(backoff, test_timeline());
  auto listener = std::make_unique<RefusingListener>(socket);
  const auto run_for = [&](std::chrono::milliseconds span) {
    const auto until = std::chrono::steady_clock::now() + span;
    while (std::chrono::steady_clock::now() < until) daemon.step(1ms), listener->serve(1ms);
  };
  run_for(600ms);
  // Attempts at 0, 20, 60, 140, 220, … ms: at most 9 in 600 ms (reconnecting at once: hundreds).
  EXPECT_GE(listener->accepted, 4);
  EXPECT_LE(listener->accepted, 9);
  EXPECT_EQ(daemon.refusals(), static_cast<std::uint64_t>(listener->accepted));
  EXPECT_EQ(log.count("warning inputd: the renderer refused the connection (clients: too many "
                      "clients); retrying in 0.02 s"),
            1)
      << log.text();
  EXPECT_EQ(log.count("warning inputd: the renderer refused"), 1) << "said once, not each time";
  EXPECT_GE(log.count("debug inputd: the renderer refused the connection (clients: too many"), 3);

  listener->reason = "peer uid 65534 may not use this socket";  // another reason: said again
  run_for(200ms);
  EXPECT_EQ(log.count("warning inputd: the renderer refused the connection (peer: uid 65534 may "
                      "not use this socket); retrying in 0.08 s"),
            1)
      << log.text();
  EXPECT_FALSE(daemon.finished());

  listener.reset();  // a slot frees: the renderer takes the daemon
  ControlServer server({.socket_path = socket});
  RecordingRenderer renderer;
  run_until(daemon, &server, renderer, [&] { return daemon.finished(); });
  EXPECT_EQ(renderer.state.number("light.azimuth"), 160.0);
  EXPECT_EQ(log.count("info inputd: connected to"), 1);
}

// The real server with no free slot: it refuses at accept, after the daemon already wrote its
// full state. Whatever reaches the daemon (the error line or a reset), it backs off.
TEST_F(InputDaemonTest, BacksOffWhenTheServerHasNoFreeSlot) {
  ControlServer server({.socket_path = socket, .max_clients = 0});
  RecordingRenderer renderer;
  DaemonOptions backoff = options();
  backoff.refusal_backoff_min = 20ms;
  backoff.refusal_backoff_max = 80ms;
  InputDaemon daemon = make_daemon(backoff, test_timeline());
  const auto until = std::chrono::steady_clock::now() + 600ms;
  while (std::chrono::steady_clock::now() < until) {
    daemon.step(1ms);
    serve_once(server, renderer, 1ms);
  }
  EXPECT_GE(daemon.refusals(), 4u);
  EXPECT_LE(daemon.refusals(), 9u);
  EXPECT_TRUE(renderer.received.empty());
}

}  // namespace
}  // namespace hatchlight::inputd
