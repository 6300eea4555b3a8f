// Show control end to end on the loopback: real UDP datagrams, sent with liblo's client API to
// the daemon's OSC port, move the light at a (fake) renderer; a bad one changes nothing and its
// sender is told why; get and status are answered to the sender.
#include <gtest/gtest.h>

#include <lo/lo.h>

#include <chrono>
#include <cstring>
#include <string>
#include <vector>

#include "control/control_state.h"
#include "inputd/input_daemon.h"
#include "socket_test_support.h"

namespace hatchlight::inputd {
namespace {

using namespace std::chrono_literals;
using control::testing_support::serve_once;
using control::testing_support::TempDir;

class Renderer : public control::RequestHandler {
 public:
  std::optional<control::Reply> handle(control::ClientId,
                                       const control::Request& request) override {
    if (request.command == control::Command::Set) {
      sets.push_back(request.assignments);
      EXPECT_TRUE(state.apply(request.assignments).ok());
    }
    return control::Reply::ok(request.seq);
  }
  std::vector<control::Update> sets;
  control::ControlState state;
};

struct Reply {
  std::string address;
  std::string types;
  std::vector<std::string> strings;
  float number = 0.0f;
};

// A show controller: sends from its own port with liblo, and collects what comes back.
class Controller {
 public:
  explicit Controller(int daemon_port)
      : server_(lo_server_new_with_proto(nullptr, LO_UDP, nullptr)),
        daemon_(lo_address_new("127.0.0.1", std::to_string(daemon_port).c_str())) {
    lo_server_add_method(server_, nullptr, nullptr, &Controller::collect, this);
  }
  ~Controller() {
    lo_address_free(daemon_);
    lo_server_free(server_);
  }
  template <class... Args>
  void send(const char* path, const char* types, Args... args) {
    ASSERT_GE(lo_send_from(daemon_, server_, LO_TT_IMMEDIATE, path, types, args...), 0);
  }
  void poll() { lo_server_recv_noblock(server_, 0); }
  std::vector<Reply> replies;

 private:
  static int collect(const char* path, const char* types, lo_arg** argv, int argc, lo_message,
                     void* self) {
    Reply reply{path, types, {}};
    // Read as bytes: liblo's argv is 4-byte aligned, lo_arg needs 8 (see osc_datagram.cpp).
    for (int i = 0; i < argc; ++i) {
      const auto* at = reinterpret_cast<const char*>(argv[i]);
      if (types[i] == 's') reply.strings.emplace_back(at);
      if (types[i] == 'f') std::memcpy(&reply.number, at, sizeof reply.number);
    }
    static_cast<Controller*>(self)->replies.push_back(std::move(reply));
    return 0;
  }
  lo_server server_;
  lo_address daemon_;
};

class OscLoopbackTest : public testing::Test {
 protected:
  OscLoopbackTest()
      : server_({.socket_path = socket_}),
        daemon_(mapping(), std::nullopt,
                DaemonOptions{.socket_path = socket_,
                              .reconnect_min = 5ms,
                              .reconnect_max = 20ms,
                              .osc = {.enabled = true, .port = 0}}),
        controller_(daemon_.osc_port()) {}

  static mapping::Mapping mapping() {
    auto parsed = mapping::Mapping::parse(
        "[input.knob0]\nkey = \"light.azimuth\"\naction = \"step\"\nstep = 10.0\n", "test.toml");
    EXPECT_TRUE(parsed.ok());
    return std::move(parsed).value();
  }

  template <class Done>
  void run_until(Done done) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (!done() && std::chrono::steady_clock::now() < deadline) {
      daemon_.step(1ms);
      serve_once(server_, renderer_, 1ms);
      controller_.poll();
    }
    ASSERT_TRUE(done()) << "timed out";
  }

  double azimuth() const { return renderer_.state.number("light.azimuth"); }

  TempDir dir_;
  std::string socket_ = dir_.file("control.sock");
  control::ControlServer server_;
  Renderer renderer_;
  InputDaemon daemon_;
  Controller controller_;
};

TEST_F(OscLoopbackTest, AMessageMovesTheLightAndABadOneChangesNothing) {
  ASSERT_NE(daemon_.osc_port(), 0);
  run_until([&] { return !renderer_.sets.empty(); });  // connected: the full state went
  controller_.send("/hatchlight/light/azimuth", "f", 123.0f);
  run_until([&] { return azimuth() == 123.0; });

  // Out of range, then a set of another key: once that arrives the bad one was handled.
  const std::size_t sets_before = renderer_.sets.size();
  controller_.send("/hatchlight/light/azimuth", "f", 400.0f);
  controller_.send("/hatchlight/set", "sT", "glow.enabled");
  run_until([&] { return renderer_.state.boolean("glow.enabled"); });
  EXPECT_EQ(azimuth(), 123.0);
  for (std::size_t i = sets_before; i < renderer_.sets.size(); ++i) {
    for (const control::Assignment& sent : renderer_.sets[i]) EXPECT_NE(sent.key, "light.azimuth");
  }
  run_until([&] { return !controller_.replies.empty(); });
  EXPECT_EQ(controller_.replies[0].address, "/hatchlight/error");
  EXPECT_EQ(controller_.replies[0].strings,
            (std::vector<std::string>{"/hatchlight/light/azimuth", "light.azimuth",
                                      "out of range [0, 360): 400"}));
  controller_.send("/hatchlight/status", "");
  run_until([&] { return controller_.replies.size() == 2; });
  EXPECT_EQ(controller_.replies[1].strings,
            (std::vector<std::string>{"renderer=connected", "osc_rejected=1"}));
}

TEST_F(OscLoopbackTest, GetAndStatusAreAnsweredToTheSender) {
  run_until([&] { return !renderer_.sets.empty(); });
  controller_.send("/hatchlight/set", "sf", "light.azimuth", 35.0f);
  controller_.send("/hatchlight/get", "s", "light.azimuth");
  controller_.send("/hatchlight/get", "s", "pcf.taps");  // nothing here has set it
  controller_.send("/hatchlight/status", "");
  run_until([&] { return controller_.replies.size() == 3; });
  EXPECT_EQ(controller_.replies[0].address, "/hatchlight/value");
  EXPECT_EQ(controller_.replies[0].types, "sf");
  EXPECT_EQ(controller_.replies[0].strings, std::vector<std::string>{"light.azimuth"});
  EXPECT_EQ(controller_.replies[0].number, 35.0f);
  EXPECT_EQ(controller_.replies[1].address, "/hatchlight/error");
  ASSERT_EQ(controller_.replies[1].strings.size(), 3u);
  EXPECT_EQ(controller_.replies[1].strings[1], "pcf.taps");
  EXPECT_EQ(controller_.replies[2].address, "/hatchlight/status");
  EXPECT_EQ(controller_.replies[2].strings,
            (std::vector<std::string>{"renderer=connected", "osc_rejected=0"}));
}

TEST_F(OscLoopbackTest, ATakenPortIsNamed) {
  auto second = OscControl::open({.enabled = true, .port = daemon_.osc_port()});
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.error().field, "osc.port");
  EXPECT_NE(second.error().message.find("Address already in use"), std::string::npos)
      << second.error().message;
}

}  // namespace
}  // namespace hatchlight::inputd
