// ControlServer and ControlClient over a real Unix socket in a temp directory.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "control/transport/client.h"
#include "control/control_state.h"
#include "control/transport/output_queue.h"
#include "control/transport/server.h"
#include "control/util/monotonic_clock.h"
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

// What a peer read until the server closed the connection (or 5 s passed).
struct ReadToEnd {
  std::string text;
  bool end_of_file = false;  // an orderly close: everything the server sent arrived
  int error = 0;             // errno of a failed recv (ECONNRESET: the server reset us)
};
ReadToEnd read_to_end(int fd) {
  ReadToEnd result;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd entry{fd, POLLIN, 0};
    if (poll(&entry, 1, 50) <= 0) continue;
    char buffer[4096];
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n > 0) {
      result.text.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    result.end_of_file = n == 0;
    result.error = n < 0 ? errno : 0;
    break;
  }
  return result;
}

// Serves until `done()` holds or 5 s pass.
template <class Done>
void serve_until(ControlServer& server, RequestHandler& handler, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!done() && std::chrono::steady_clock::now() < deadline) serve_once(server, handler);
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

// One blocking call on a fresh connection, as `hatchlight ctl` makes it.
Result<Response> call_once(const std::string& path, const Request& request,
                           std::chrono::milliseconds timeout) {
  ControlClient client(path);
  EXPECT_TRUE(client.connect().ok());
  return client.call(request, timeout);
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
    // Range is checked by the server's parse, not trusted from the client.
    return call_once(server.path(),
                     set_request(5, {{"light.azimuth", 10.0}, {"light.elevation", 120.0}}), 2s);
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

// Lets uid 65534 reach the socket through the test's private directories.
void let_other_users_reach(const std::string& socket_path) {
  namespace fs = std::filesystem;
  const std::string temp = fs::temp_directory_path().string();
  for (fs::path p = fs::path(socket_path).parent_path();
       p.string().size() > temp.size() && p.string().rfind(temp, 0) == 0; p = p.parent_path()) {
    fs::permissions(p, fs::perms::others_exec, fs::perm_options::add);
  }
}

// A forked child connected as uid 65534 (primary group `gid`): it asks for status, then copies
// whatever the server sends to `output` until the server closes. Needs root.
struct OtherUserClient {
  pid_t pid = -1;
  UniqueFd output;
};
OtherUserClient connect_as_other_user(const std::string& socket_path, gid_t gid) {
  let_other_users_reach(socket_path);
  int pipe_fds[2];
  EXPECT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  if (child == 0) {
    close(pipe_fds[0]);
    if (setgid(gid) != 0 || setuid(65534) != 0) _exit(2);
    UniqueFd fd(socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
    const sockaddr_un address = unix_address(socket_path).value();
    if (connect(fd.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
      _exit(3);
    const std::string status = "hatchlight/1 5 0 status\n";
    // A refused peer may find the socket closed already; what the server said is still there.
    [[maybe_unused]] ssize_t sent = send(fd.get(), status.data(), status.size(), MSG_NOSIGNAL);
    char buffer[512];
    for (ssize_t n; (n = recv(fd.get(), buffer, sizeof buffer, 0)) > 0;) {
      if (write(pipe_fds[1], buffer, static_cast<std::size_t>(n)) != n) _exit(5);
    }
    _exit(0);
  }
  close(pipe_fds[1]);
  fcntl(pipe_fds[0], F_SETFL, O_NONBLOCK);
  return {child, UniqueFd(pipe_fds[0])};
}

std::string read_available(int fd) {
  std::string text;
  char buffer[512];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

// SO_PEERCRED over a real socket: the first line the server sends a client of uid 65534
// (primary group `gid`). Needs root.
std::string first_line_as_other_user(ControlServer& server, FakeRenderer& renderer, gid_t gid) {
  OtherUserClient client = connect_as_other_user(server.path(), gid);
  std::string heard;
  serve_until(server, renderer, [&] {
    heard += read_available(client.output.get());
    return heard.find('\n') != std::string::npos;
  });
  kill(client.pid, SIGKILL);
  waitpid(client.pid, nullptr, 0);
  return heard.substr(0, heard.find('\n'));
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

TEST_F(ServerClientTest, AFullServerGivesAPrivilegedClientTheLongestIdleSlot) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to connect as another user";
  ServerOptions two_slots = options();
  two_slots.allowed_gid = 4242;
  two_slots.max_clients = 2;
  ControlServer server(two_slots);
  chmod(server.path().c_str(), 0666);
  // Two unprivileged clients take the slots; the first has been idle longer.
  std::vector<OtherUserClient> holders;
  std::vector<std::string> heard(2);
  for (std::size_t i = 0; i < 2; ++i) {
    holders.push_back(connect_as_other_user(server.path(), 4242));
    serve_until(server, renderer, [&] {
      heard[i] += read_available(holders[i].output.get());
      return heard[i] == "ok 5 changes=0\n";
    });
    ASSERT_EQ(heard[i], "ok 5 changes=0\n");
  }
  ASSERT_EQ(server.client_count(), 2u);
  // We are root: privileged, so the idlest unprivileged client makes room.
  Result<Response> reply = while_serving(server, renderer, [&] {
    return call_once(server.path(), {.seq = 9, .command = Command::Status}, 2s);
  });
  ASSERT_TRUE(reply.ok()) << reply.error().message;
  EXPECT_EQ(reply.value().reply, Reply::ok(9, {{"changes", "0"}}));
  serve_until(server, renderer, [&] {
    heard[0] += read_available(holders[0].output.get());
    return heard[0].find('\n', heard[0].find('\n') + 1) != std::string::npos;
  });
  EXPECT_EQ(heard[0],
            "ok 5 changes=0\nerror 0 clients dropped to make room for a privileged client\n");
  for (int i = 0; i < 5; ++i) serve_once(server, renderer);
  heard[1] += read_available(holders[1].output.get());
  EXPECT_EQ(heard[1], "ok 5 changes=0\n");  // the other one is still served
  for (OtherUserClient& holder : holders) {
    kill(holder.pid, SIGKILL);
    waitpid(holder.pid, nullptr, 0);
  }
}

TEST_F(ServerClientTest, ARefusedClientReadsWhyInsteadOfAReset) {
  ServerOptions one_slot = options();
  one_slot.max_clients = 1;
  ControlServer server(one_slot);
  // We are privileged, but so is the client holding the one slot: nobody makes room.
  UniqueFd holder = raw_connect(server.path());
  serve_until(server, renderer, [&] { return server.client_count() == 1; });
  UniqueFd refused = raw_connect(server.path());
  write_all(refused.get(), "hatchlight/1 5 0 status\n");  // unread by the server
  auto reader = std::async(std::launch::async, [&] { return read_to_end(refused.get()); });
  while (reader.wait_for(0s) != std::future_status::ready) serve_once(server, renderer);
  const ReadToEnd got = reader.get();
  EXPECT_EQ(got.text, "error 0 clients too many clients (1)\n");
  EXPECT_TRUE(got.end_of_file) << std::strerror(got.error);
  EXPECT_EQ(server.client_count(), 1u);
  // The client library hands the refusal over as the reply.
  Result<Response> reply = while_serving(server, renderer, [&] {
    return call_once(server.path(), {.seq = 6, .command = Command::Status}, 2s);
  });
  ASSERT_TRUE(reply.ok()) << reply.error().message;
  EXPECT_EQ(reply.value().reply, Reply::failure(0, {"clients", "too many clients (1)"}));
}

TEST_F(ServerClientTest, AnIdleClientIsToldWhyAndClosedWhileAnActiveOneStays) {
  ServerOptions short_idle = options();
  short_idle.idle_timeout = 300ms;
  ControlServer server(short_idle);
  UniqueFd idle = raw_connect(server.path());
  write_all(idle.get(), "hatchlight/1 1 0 stat");  // not a complete request
  UniqueFd active = raw_connect(server.path());
  serve_until(server, renderer, [&] { return server.client_count() == 2; });
  const int wait_ms = server.poll_timeout_ms(monotonic_ns());
  EXPECT_GT(wait_ms, 0);
  EXPECT_LE(wait_ms, 300);
  auto idle_reader = std::async(std::launch::async, [&] { return read_to_end(idle.get()); });
  auto active_work = std::async(std::launch::async, [&] {
    std::vector<std::string> replies;
    for (int seq = 1; seq <= 6; ++seq) {  // one request every 100 ms: never idle for 300 ms
      write_all(active.get(), "hatchlight/1 " + std::to_string(seq) + " 0 status\n");
      std::vector<std::string> got = read_lines(active.get(), 1);
      replies.insert(replies.end(), got.begin(), got.end());
      std::this_thread::sleep_for(100ms);
    }
    return replies;
  });
  // Served as the kiosk does: poll() sleeps until a descriptor or the server's own deadline.
  while (idle_reader.wait_for(0s) != std::future_status::ready) {
    std::vector<pollfd> fds;
    server.append_poll_fds(fds);
    poll(fds.data(), fds.size(), server.poll_timeout_ms(monotonic_ns()));
    server.service(fds, renderer);
  }
  const ReadToEnd got = idle_reader.get();
  EXPECT_EQ(got.text, "error 0 idle no request for 0.3 s\n");
  EXPECT_TRUE(got.end_of_file) << std::strerror(got.error);
  EXPECT_EQ(server.client_count(), 1u);  // the active one
  while (active_work.wait_for(0s) != std::future_status::ready) serve_once(server, renderer);
  EXPECT_EQ(active_work.get().size(), 6u);
}

TEST_F(ServerClientTest, AWaitingCallSurfacesTheServersSeqZeroError) {
  ServerOptions short_idle = options();
  short_idle.idle_timeout = 200ms;
  ControlServer server(short_idle);
  // The screenshot is never answered: the idle timeout ends the wait, and the caller learns why.
  Result<Response> reply = while_serving(server, renderer, [&] {
    return call_once(server.path(), {.seq = 3, .command = Command::Screenshot}, 3s);
  });
  ASSERT_TRUE(reply.ok()) << reply.error().message;
  EXPECT_EQ(reply.value().reply, Reply::failure(0, {"idle", "no request for 0.2 s"}));
}

// Counts the replies on a raw connection, png payloads skipped.
struct ReplyCounter {
  void feed(std::string_view bytes) {
    buffer.append(bytes);
    for (;;) {
      if (payload_left > 0) {
        const std::size_t taken = std::min(payload_left, buffer.size());
        buffer.erase(0, taken);
        payload_left -= taken;
        if (payload_left > 0) return;
        ++pngs;
        continue;
      }
      const std::size_t newline = buffer.find('\n');
      if (newline == std::string::npos) return;
      Result<Reply> reply = parse_reply(std::string_view(buffer).substr(0, newline));
      buffer.erase(0, newline + 1);
      ASSERT_TRUE(reply.ok());
      if (reply.value().kind == Reply::Kind::Png) {
        payload_left = reply.value().png_bytes;
      } else {
        ++lines;
        if (reply.value().error.field == "screenshot") ++screenshot_errors;
      }
    }
  }
  std::size_t replies() const { return pngs + lines; }
  std::string buffer;
  std::size_t payload_left = 0;
  std::size_t pngs = 0, lines = 0, screenshot_errors = 0;
};

TEST_F(ServerClientTest, AReaderKeeping300ScreenshotsOutstandingHasOneInFlight) {
  ServerOptions unlimited = options();
  unlimited.rate_per_second = unlimited.rate_burst = 1e6;
  ControlServer server(unlimited);
  const std::vector<std::uint8_t> png(256u << 10, 0x5a);
  UniqueFd fd = raw_connect(server.path());
  // The client keeps 300 screenshot requests outstanding and reads steadily: a new request
  // for every reply, 3000 replies in all.
  auto client = std::async(std::launch::async, [&] {
    ReplyCounter counter;
    std::uint64_t seq = 0;
    auto request = [&] {
      write_all(fd.get(), "hatchlight/1 " + std::to_string(++seq) + " 0 screenshot\n");
    };
    for (int i = 0; i < 300; ++i) request();
    const auto deadline = std::chrono::steady_clock::now() + 8s;
    while (counter.replies() < 3000 && std::chrono::steady_clock::now() < deadline) {
      pollfd entry{fd.get(), POLLIN, 0};
      if (poll(&entry, 1, 50) <= 0) continue;
      char buffer[65536];
      const ssize_t n = recv(fd.get(), buffer, sizeof buffer, 0);
      if (n <= 0) break;
      const std::size_t before = counter.replies();
      counter.feed({buffer, static_cast<std::size_t>(n)});
      for (std::size_t i = before; i < counter.replies(); ++i) request();
    }
    return counter;
  });
  // The renderer's side: every pending screenshot is answered after each round, as after a frame.
  std::size_t most_pending = 0, most_output_bytes = 0;
  while (client.wait_for(0s) != std::future_status::ready) {
    serve_once(server, renderer, 1ms);
    most_pending = std::max(most_pending, renderer.pending_screenshots.size());
    for (auto [id, seq] : renderer.pending_screenshots) server.send_png(id, seq, png);
    renderer.pending_screenshots.clear();
    most_output_bytes = std::max(most_output_bytes, server.output_bytes());
  }
  const ReplyCounter counter = client.get();
  EXPECT_GE(counter.replies(), 3000u);
  EXPECT_GE(counter.pngs, 2u);  // screenshots keep coming, one at a time
  EXPECT_EQ(counter.screenshot_errors, counter.lines);
  EXPECT_EQ(most_pending, 1u);
  // One png in flight and some error lines, never a png per outstanding request.
  EXPECT_LE(most_output_bytes, png.size() + 2 * kOutputChunkBytes);
}

TEST_F(ServerClientTest, AClientThatStopsReadingFreesItsScreenshotSlot) {
  ServerOptions short_stall = options();
  short_stall.write_stall = 300ms;
  short_stall.max_screenshots_in_flight = 1;
  ControlServer server(short_stall);
  // Far more than the socket's buffers hold, so the payload waits on the peer.
  const std::vector<std::uint8_t> png(8u << 20, 0x5a);
  UniqueFd stalled = raw_connect(server.path());
  write_all(stalled.get(), "hatchlight/1 1 0 screenshot\n");
  serve_until(server, renderer, [&] { return !renderer.pending_screenshots.empty(); });
  ASSERT_EQ(renderer.pending_screenshots.size(), 1u);
  server.send_png(renderer.pending_screenshots[0].first, 1, png);
  renderer.pending_screenshots.clear();
  // The one slot is taken: another connection's screenshot is refused while the payload waits.
  UniqueFd other = raw_connect(server.path());
  write_all(other.get(), "hatchlight/1 7 0 screenshot\n");
  const std::vector<std::string> refused =
      while_serving(server, renderer, [&] { return read_lines(other.get(), 1); });
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].rfind("error 7 screenshot busy", 0), 0u) << refused[0];
  // Served as the kiosk does: poll() sleeps until a descriptor or the server's own deadline.
  const auto started = std::chrono::steady_clock::now();
  while (renderer.disconnected.empty() && std::chrono::steady_clock::now() < started + 5s) {
    std::vector<pollfd> fds;
    server.append_poll_fds(fds);
    poll(fds.data(), fds.size(), server.poll_timeout_ms(monotonic_ns()));
    server.service(fds, renderer);
  }
  ASSERT_EQ(renderer.disconnected.size(), 1u);  // the stalled one, after 0.3 s without progress
  EXPECT_EQ(server.client_count(), 1u);
  write_all(other.get(), "hatchlight/1 8 0 screenshot\n");
  serve_until(server, renderer, [&] { return !renderer.pending_screenshots.empty(); });
  EXPECT_EQ(renderer.pending_screenshots.size(), 1u);  // the slot is free again
}

// `count` get requests of about 120 bytes of reply each, as one string to send.
std::string many_gets(int count) {
  std::string requests;
  for (int seq = 1; seq <= count; ++seq) {
    requests += "hatchlight/1 " + std::to_string(seq) +
                " 0 get light.azimuth light.elevation light.distance pcf.taps style technique\n";
  }
  return requests;
}

TEST_F(ServerClientTest, AClientThatDoesNotReadIsDroppedAtItsCap) {
  ServerOptions capped = options();
  capped.max_client_output_bytes = 64u << 10;
  capped.rate_per_second = capped.rate_burst = 1e6;
  ControlServer server(capped);
  UniqueFd fd = raw_connect(server.path());
  const std::string requests = many_gets(4000);  // nothing read
  auto writer = std::async(std::launch::async,
                           [&] { send(fd.get(), requests.data(), requests.size(), MSG_NOSIGNAL); });
  serve_until(server, renderer, [&] { return !renderer.disconnected.empty(); });
  ASSERT_EQ(renderer.disconnected.size(), 1u);
  EXPECT_EQ(server.client_count(), 0u);
  EXPECT_EQ(server.output_bytes(), 0u);  // the backlog is freed with the client
  auto reader = std::async(std::launch::async, [&] { return read_to_end(fd.get()); });
  while (reader.wait_for(0s) != std::future_status::ready) serve_once(server, renderer);
  writer.get();
  const ReadToEnd got = reader.get();
  EXPECT_TRUE(got.end_of_file) << std::strerror(got.error);
  EXPECT_LT(got.text.size(), requests.size());  // far from every reply
}

TEST_F(ServerClientTest, AllClientsTogetherAreCappedAndTheLargestBacklogGoes) {
  ServerOptions capped = options();
  capped.max_total_output_bytes = 128u << 10;
  capped.rate_per_second = capped.rate_burst = 1e6;
  ControlServer server(capped);
  UniqueFd small = raw_connect(server.path());
  UniqueFd large = raw_connect(server.path());
  serve_until(server, renderer, [&] { return server.client_count() == 2; });
  write_all(small.get(), "hatchlight/1 1 0 status\n");
  const std::string requests = many_gets(4000);
  auto writer = std::async(std::launch::async, [&] {
    send(large.get(), requests.data(), requests.size(), MSG_NOSIGNAL);
  });
  serve_until(server, renderer, [&] { return !renderer.disconnected.empty(); });
  ASSERT_EQ(renderer.disconnected.size(), 1u);
  EXPECT_EQ(renderer.disconnected[0], ClientId{2});  // the one not reading its 4000 replies
  EXPECT_EQ(server.client_count(), 1u);
  EXPECT_EQ(read_lines(small.get(), 1), std::vector<std::string>{"ok 1 changes=0"});
  shutdown(large.get(), SHUT_RDWR);
  writer.get();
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
