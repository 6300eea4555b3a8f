// Why a device is absent, in the daemon's devices report: sent to a renderer that takes it, and
// left out (the report sent again without) for a renderer older than that, which refuses it.
#include <gtest/gtest.h>

#include "inputd_test_fixture.h"

namespace hatchlight::inputd {
namespace {

// Refuses a report that says why, as a parser of `name=connected|absent` only did.
class RendererBeforeAbsenceReasons : public RecordingRenderer {
 public:
  std::optional<control::Reply> handle(control::ClientId from,
                                       const control::Request& request) override {
    for (const control::DevicePresence& device : request.devices) {
      if (device.absent_reason.empty()) continue;
      ++refused_reports;
      return control::Reply::failure(request.seq,
                                     {device.name, "expected connected or absent, got 'absent:'"});
    }
    return RecordingRenderer::handle(from, request);
  }
  int refused_reports = 0;
};

TEST_F(InputDaemonTest, SaysWhyADeviceIsAbsentUnlessTheRendererRefusesIt) {
  std::vector<control::DevicePresence> presence = {{"camera.flashlight", false, "no camera"}};
  auto server = std::make_unique<ControlServer>(control::ServerOptions{.socket_path = socket});
  RendererBeforeAbsenceReasons older;
  InputDaemon daemon = make_daemon(std::make_unique<FakeDevices>(&presence));
  run_until(daemon, server.get(), older, [&] { return !older.device_reports.empty(); });
  EXPECT_EQ(older.refused_reports, 1);
  const std::vector<control::DevicePresence> without = {{"camera.flashlight", false},
                                                        {"sim.timeline", true}};
  EXPECT_EQ(older.device_reports[0], without);

  RecordingRenderer current;  // the next connection tries again, and this one takes it
  server.reset();
  server = std::make_unique<ControlServer>(control::ServerOptions{.socket_path = socket});
  run_until(daemon, server.get(), current, [&] { return !current.device_reports.empty(); });
  ASSERT_FALSE(current.device_reports[0].empty());
  EXPECT_EQ(current.device_reports[0][0].absent_reason, "no camera");
}

}  // namespace
}  // namespace hatchlight::inputd
