#pragma once
// What the daemon-loop tests share (inputd_sim_test.cpp, inputd_device_reasons_test.cpp): the
// mapping and timeline they drive, a fake renderer that records what it is sent, devices whose
// presence a test sets, and the daemon fixture.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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
  std::optional<control::Reply> handle(control::ClientId from,
                                       const control::Request& request) override {
    if (request.command == control::Command::Devices) {
      device_reports.push_back(request.devices);
      client = from;
      if (power) return control::Reply::ok(request.seq, {{"power", *power}});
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
  std::optional<std::string> power;  // answered to `devices` when set, as the kiosk does
  control::ClientId client = {};     // the one that sent `devices`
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
  void set_quiet(bool quiet, std::int64_t) override { quiet_calls.push_back(quiet); }
  std::vector<bool> quiet_calls;

 private:
  std::vector<control::DevicePresence>* presence_;
};

class InputDaemonTest : public testing::Test {
 protected:
  DaemonOptions options() const {
    return DaemonOptions{.socket_path = socket, .reconnect_min = 5ms, .reconnect_max = 20ms};
  }

  InputDaemon make_daemon(std::unique_ptr<LiveInputs> live = nullptr) {
    return make_daemon(options(), test_timeline(), std::move(live));
  }

  InputDaemon make_daemon(DaemonOptions daemon_options, const std::string& timeline_text,
                          std::unique_ptr<LiveInputs> live = nullptr) {
    auto mapping = mapping::Mapping::parse(kMapping, "test.toml");
    auto timeline = sim::parse_timeline(timeline_text, "test.timeline");
    if (!mapping) ADD_FAILURE() << mapping.error().describe();
    if (!timeline) ADD_FAILURE() << timeline.error().describe();
    return InputDaemon(std::move(mapping).value(), std::move(timeline).value(),
                       std::move(daemon_options), std::move(live));
  }

  // Alternates daemon and server (if any) until `done` or `patience` passes.
  template <class Done>
  void run_until(InputDaemon& daemon, ControlServer* server, RecordingRenderer& renderer, Done done,
                 std::chrono::seconds patience = 5s) {
    const auto deadline = std::chrono::steady_clock::now() + patience;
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

}  // namespace
}  // namespace hatchlight::inputd
