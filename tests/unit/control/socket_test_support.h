#pragma once
// Helpers for tests that run a real ControlServer: a private temp directory and a loop that
// services the server while client code runs on another thread.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "control/control_state.h"
#include "control/transport/server.h"

namespace hatchlight::control::testing_support {

class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "hatchlight-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// What the renderer does: owns a ControlState, defers screenshots to "after the next frame".
class FakeRenderer : public RequestHandler {
 public:
  std::optional<Reply> handle(ClientId client, const Request& request) override {
    ++handled;
    switch (request.command) {
      case Command::Set: {
        Result<ChangeSet> changes = state.apply(request.assignments);
        if (!changes) return Reply::failure(request.seq, changes.error());
        return Reply::ok(request.seq);
      }
      case Command::Get:
        return Reply::ok(request.seq, to_fields(state.values(request.keys)));
      case Command::Status:
        return Reply::ok(request.seq, {{"changes", std::to_string(state.change_count())}});
      case Command::Screenshot:
        pending_screenshots.push_back({client, request.seq});
        return std::nullopt;
      case Command::Devices:
        return Reply::ok(request.seq);
    }
    return std::nullopt;
  }
  void on_disconnect(ClientId client) override { disconnected.push_back(client); }

  ControlState state;
  int handled = 0;
  std::vector<std::pair<ClientId, std::uint64_t>> pending_screenshots;
  std::vector<ClientId> disconnected;
};

// One poll() + service() round of the server, waiting at most `wait`.
inline void serve_once(ControlServer& server, RequestHandler& handler,
                       std::chrono::milliseconds wait = std::chrono::milliseconds(5)) {
  std::vector<pollfd> fds;
  server.append_poll_fds(fds);
  poll(fds.data(), fds.size(), static_cast<int>(wait.count()));
  server.service(fds, handler);
}

// Runs `work` on a thread, servicing `server` on this one until it finishes (or 10 s pass).
template <class Work>
auto while_serving(ControlServer& server, RequestHandler& handler, Work work) {
  auto result = std::async(std::launch::async, std::move(work));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    if (std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "client work did not finish";
      break;
    }
    serve_once(server, handler);
  }
  return result.get();
}

}  // namespace hatchlight::control::testing_support
