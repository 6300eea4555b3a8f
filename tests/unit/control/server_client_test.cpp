// ControlServer and ControlClient over a real Unix socket in a temp directory.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "control/transport/client.h"
#include "control/control_state.h"
#include "control/transport/server.h"
#include "control/transport/unix_address.h"
#include "socket_test_support.h"

namespace hatchlight::control {
namespace {

using namespace std::chrono_literals;
using testing_support::FakeRenderer;
using testing_support::serve_once;
using testing_support::TempDir;
using testing_support::while_serving;

Request set_request(std::uint64_t seq, Update update) {
  return {.seq = seq, .t_ns = 0, .command = Command::Set, .assignments = std::move(update)};
}

UniqueFd raw_connect(const std::string& path) {
  UniqueFd fd(socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
  const sockaddr_un address = unix_address(path).value();
  EXPECT_EQ(connect(fd.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  return fd;
}

void write_all(int fd, const std::string& bytes) {
  ASSERT_EQ(send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL), static_cast<ssize_t>(bytes.size()));
}

// Reads until `lines` newline-terminated lines arrived (or 5 s pass).
std::vector<std::string> read_lines(int fd, std::size_t lines) {
  std::string text;
  std::vector<std::string> result;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (result.size() < lines && std::chrono::steady_clock::now() < deadline) {
    pollfd entry{fd, POLLIN, 0};
    if (poll(&entry, 1, 50) <= 0) continue;
    char buffer[4096];
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    for (std::size_t newline; (newline = text.find('\n')) != std::string::npos;) {
      result.push_back(text.substr(0, newline));
      text.erase(0, newline + 1);
    }
  }
  return result;
}

class ServerClientTest : public testing::Test {
 protected:
  ServerOptions options() const { return {.socket_path = dir.file("run/control.sock")}; }
  TempDir dir;
  FakeRenderer renderer;
};

TEST_F(ServerClientTest, CreatesParentDirectoryAndSocketWithMode0660) {
  ControlServer server(options());
  struct stat info {};
  ASSERT_EQ(stat(server.path().c_str(), &info), 0);
  EXPECT_TRUE(S_ISSOCK(info.st_mode));
  EXPECT_EQ(info.st_mode & 0777, 0660u);
}

TEST_F(ServerClientTest, RemovesSocketFileOnDestruction) {
  { ControlServer server(options()); }
  EXPECT_FALSE(std::filesystem::exists(options().socket_path));
}

TEST_F(ServerClientTest, SetThenGetThenStatus) {
  ControlServer server(options());
  auto replies = while_serving(server, renderer, [&] {
    ControlClient client(server.path());
    EXPECT_TRUE(client.connect().ok());
    std::vector<Reply> got;
    got.push_back(
        client.call(set_request(1, {{"light.azimuth", 35.0}, {"style", std::string("copper")}}), 2s)
            .value()
            .reply);
    got.push_back(
        client.call({.seq = 2, .command = Command::Get, .keys = {"light.azimuth", "style"}}, 2s)
            .value()
            .reply);
    got.push_back(client.call({.seq = 3, .command = Command::Status}, 2s).value().reply);
    return got;
  });
  ASSERT_EQ(replies.size(), 3u);
  EXPECT_EQ(replies[0], Reply::ok(1));
  EXPECT_EQ(replies[1], Reply::ok(2, {{"light.azimuth", "35"}, {"style", "copper"}}));
  EXPECT_EQ(replies[2], Reply::ok(3, {{"changes", "1"}}));
}

TEST_F(ServerClientTest, InvalidRequestIsAnsweredWithErrorAndStateKept) {
  ControlServer server(options());
  const std::string before = renderer.state.encode_all();
  auto reply = while_serving(server, renderer, [&] {
    ControlClient client(server.path());
    EXPECT_TRUE(client.connect().ok());
    // Range is checked by the server's parse, not trusted from the client.
    return client.call(set_request(5, {{"light.azimuth", 10.0}, {"light.elevation", 120.0}}), 2s);
  });
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(reply.value().reply.kind, Reply::Kind::Error);
  EXPECT_EQ(reply.value().reply.seq, 5u);
  EXPECT_EQ(reply.value().reply.error.field, "light.elevation");
  EXPECT_EQ(renderer.state.encode_all(), before);
  EXPECT_EQ(renderer.handled, 0);
}

TEST_F(ServerClientTest, DeferredScreenshotDeliversExactPayload) {
  ControlServer server(options());
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (int i = 0; i < 300000; ++i) png.push_back(static_cast<std::uint8_t>(i * 7));
  png.push_back('\n');  // payload bytes that look like line ends must not confuse the client
  auto future = std::async(std::launch::async, [&] {
    ControlClient client(server.path());
    EXPECT_TRUE(client.connect().ok());
    return client.call({.seq = 77, .command = Command::Screenshot}, 5s);
  });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (renderer.pending_screenshots.empty() && std::chrono::steady_clock::now() < deadline) {
    serve_once(server, renderer);
  }
  ASSERT_EQ(renderer.pending_screenshots.size(), 1u);
  for (int frame = 0; frame < 3; ++frame) serve_once(server, renderer, 1ms);  // frames pass
  server.send_png(renderer.pending_screenshots[0].first, renderer.pending_screenshots[0].second,
                  png);
  while (future.wait_for(0s) != std::future_status::ready) serve_once(server, renderer);
  Result<Response> response = future.get();
  ASSERT_TRUE(response.ok()) << response.error().message;
  EXPECT_EQ(response.value().reply, Reply::png_header(77, png.size()));
  EXPECT_EQ(response.value().png, png);
}

TEST_F(ServerClientTest, DisconnectedPeerIsDroppedAndLateRepliesIgnored) {
  ControlServer server(options());
  {
    UniqueFd fd = raw_connect(server.path());
    write_all(fd.get(), "hatchlight/1 1 0 screenshot\nhatchlight/1 2 0 set light.azim");
    for (int i = 0; i < 20 && renderer.pending_screenshots.empty(); ++i)
      serve_once(server, renderer);
    EXPECT_EQ(server.client_count(), 1u);
  }  // the peer closes mid-line with a screenshot pending
  for (int i = 0; i < 20 && renderer.disconnected.empty(); ++i) serve_once(server, renderer);
  ASSERT_EQ(renderer.pending_screenshots.size(), 1u);
  ASSERT_EQ(renderer.disconnected.size(), 1u);
  EXPECT_EQ(renderer.disconnected[0], renderer.pending_screenshots[0].first);
  EXPECT_EQ(server.client_count(), 0u);
  EXPECT_FALSE(server.connected(renderer.pending_screenshots[0].first));
  const std::vector<std::uint8_t> png(100, 1);
  server.send_png(renderer.pending_screenshots[0].first, 1, png);  // must not crash or SIGPIPE
  server.send_reply(renderer.pending_screenshots[0].first, Reply::ok(1));
}

TEST_F(ServerClientTest, OversizeLineIsAnErrorAndTheConnectionStaysUsable) {
  ControlServer server(options());
  UniqueFd fd = raw_connect(server.path());
  write_all(fd.get(), "hatchlight/1 1 0 set light.azimuth=" + std::string(5000, '1') + "\n" +
                          "hatchlight/1 2 0 get pcf.taps\n");
  std::vector<std::string> lines;
  auto reader = std::async(std::launch::async, [&] { return read_lines(fd.get(), 2); });
  while (reader.wait_for(0s) != std::future_status::ready) serve_once(server, renderer);
  lines = reader.get();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(lines[0].starts_with("error 0 line ")) << lines[0];
  EXPECT_EQ(lines[1], "ok 2 pcf.taps=8");
}

TEST_F(ServerClientTest, RateLimitAnswersExcessWithErrors) {
  ServerOptions limited = options();
  limited.rate_per_second = 1.0;
  limited.rate_burst = 5.0;
  ControlServer server(limited);
  UniqueFd fd = raw_connect(server.path());
  std::string burst;
  for (int seq = 1; seq <= 20; ++seq)
    burst += "hatchlight/1 " + std::to_string(seq) + " 0 status\n";
  write_all(fd.get(), burst);
  auto reader = std::async(std::launch::async, [&] { return read_lines(fd.get(), 20); });
  while (reader.wait_for(0s) != std::future_status::ready) serve_once(server, renderer);
  const std::vector<std::string> lines = reader.get();
  ASSERT_EQ(lines.size(), 20u);
  int ok = 0, limited_count = 0;
  for (const std::string& line : lines) {
    ok += line.starts_with("ok ");
    limited_count += line.find(" rate ") != std::string::npos && line.starts_with("error ");
  }
  EXPECT_GE(ok, 5);
  EXPECT_LE(ok, 6);  // the burst, plus at most one token refilled during the test
  EXPECT_EQ(ok + limited_count, 20);
  EXPECT_EQ(renderer.handled, ok);
}

TEST_F(ServerClientTest, ManyClientsAreServedIndependently) {
  ControlServer server(options());
  auto replies = while_serving(server, renderer, [&] {
    std::vector<ControlClient> clients;
    for (int i = 0; i < 5; ++i) {
      clients.emplace_back(server.path());
      EXPECT_TRUE(clients.back().connect().ok());
    }
    std::vector<Reply> got;
    for (std::size_t i = 0; i < clients.size(); ++i) {
      got.push_back(clients[i]
                        .call(set_request(i + 1, {{"pcf.taps", std::int64_t(i + 1)}}), 2s)
                        .value()
                        .reply);
    }
    return got;
  });
  for (std::size_t i = 0; i < replies.size(); ++i) EXPECT_EQ(replies[i], Reply::ok(i + 1));
  EXPECT_EQ(renderer.state.integer("pcf.taps"), 5);
}

TEST_F(ServerClientTest, StaleSocketIsReplacedLiveOneIsNot) {
  const std::string path = options().socket_path;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  {
    UniqueFd stale(socket(AF_UNIX, SOCK_STREAM, 0));
    const sockaddr_un address = unix_address(path).value();
    ASSERT_EQ(bind(stale.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  }  // closed without unlink: what a crashed renderer leaves
  ControlServer server(options());
  EXPECT_THROW(ControlServer second(options()), std::system_error);
  EXPECT_TRUE(std::filesystem::exists(path));  // the failed second server left ours alone
}

TEST_F(ServerClientTest, RefusesToReplaceAFileThatIsNotASocket) {
  std::filesystem::create_directories(dir.file("run"));
  std::ofstream(options().socket_path) << "not a socket";
  EXPECT_THROW(ControlServer server(options()), std::system_error);
}

// SO_PEERCRED over a real socket: a forked child drops to uid 65534 (and the given primary
// group), connects and reports the first line it reads. Needs root to change uid.
std::string first_line_as_other_user(ControlServer& server, FakeRenderer& renderer, gid_t gid) {
  namespace fs = std::filesystem;
  const std::string temp = fs::temp_directory_path().string();
  for (fs::path p = fs::path(server.path()).parent_path();
       p.string().size() > temp.size() && p.string().rfind(temp, 0) == 0; p = p.parent_path()) {
    fs::permissions(p, fs::perms::others_exec, fs::perm_options::add);  // let uid 65534 reach it
  }
  int pipe_fds[2];
  EXPECT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  if (child == 0) {
    close(pipe_fds[0]);
    if (setgid(gid) != 0 || setuid(65534) != 0) _exit(2);
    UniqueFd fd(socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
    const sockaddr_un address = unix_address(server.path()).value();
    if (connect(fd.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
      _exit(3);
    const std::string status = "hatchlight/1 5 0 status\n";
    // A refused peer may find the socket closed already; what the server said is still there.
    [[maybe_unused]] ssize_t sent = send(fd.get(), status.data(), status.size(), MSG_NOSIGNAL);
    char buffer[512];
    const ssize_t n = recv(fd.get(), buffer, sizeof buffer, 0);
    if (n > 0 && write(pipe_fds[1], buffer, static_cast<std::size_t>(n)) != n) _exit(5);
    _exit(0);
  }
  close(pipe_fds[1]);
  const int exit_status = while_serving(server, renderer, [&] {
    int status = 0;
    waitpid(child, &status, 0);
    return status;
  });
  EXPECT_TRUE(WIFEXITED(exit_status) && WEXITSTATUS(exit_status) == 0)
      << "child status " << exit_status;
  char buffer[512];
  const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
  close(pipe_fds[0]);
  const std::string text(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
  return text.substr(0, text.find('\n'));
}

TEST_F(ServerClientTest, PeerOfAnotherUserIsRefused) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to connect as another user";
  ControlServer server(options());
  chmod(server.path().c_str(), 0666);  // past the file mode: only SO_PEERCRED stands in the way
  const std::string line = first_line_as_other_user(server, renderer, 65534);
  EXPECT_EQ(line.rfind("error 0 peer uid 65534 ", 0), 0u) << line;
  EXPECT_EQ(renderer.handled, 0);
}

TEST_F(ServerClientTest, PeerInTheAllowedGroupIsServed) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to connect as another user";
  ServerOptions with_group = options();
  with_group.allowed_gid = 4242;
  ControlServer server(with_group);
  chmod(server.path().c_str(), 0666);
  EXPECT_EQ(first_line_as_other_user(server, renderer, 4242), "ok 5 changes=0");
  EXPECT_EQ(renderer.handled, 1);
}

TEST_F(ServerClientTest, ClientReportsAbsentServer) {
  ControlClient client(dir.file("nobody.sock"));
  Status connected = client.connect();
  ASSERT_FALSE(connected.ok());
  EXPECT_EQ(connected.error().field, "socket");
  EXPECT_FALSE(client.connected());
}

TEST_F(ServerClientTest, ClientTimesOutWhenNoReplyComes) {
  ControlServer server(options());
  ControlClient client(server.path());
  ASSERT_TRUE(client.connect().ok());
  // Nobody services the server: the request is accepted by the kernel but never answered.
  Result<Response> response = client.call({.seq = 1, .command = Command::Status}, 100ms);
  ASSERT_FALSE(response.ok());
  EXPECT_EQ(response.error().field, "timeout");
}

}  // namespace
}  // namespace hatchlight::control
