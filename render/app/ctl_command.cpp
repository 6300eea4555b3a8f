#include "app/ctl_command.h"

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <span>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/ctl_room_command.h"
#include "app/status_json.h"
#include "control/transport/client.h"
#include "control/util/monotonic_clock.h"
#include "control/protocol.h"
#include "control/transport/socket_path.h"
#include "control/vocabulary.h"

namespace hatchlight::app {

namespace {

using control::Command;
using control::Reply;
using control::Request;

constexpr int kExitErrorReply = 1;
constexpr int kExitNoServer = 2;

struct CtlOptions {
  std::string socket_path = control::default_socket_path();
  int timeout_ms = 5000;
  std::vector<std::string> assignments;  // set
  std::vector<std::string> keys;         // get
  std::string screenshot_path;           // screenshot
  bool json = false;                     // status --json
};

[[noreturn]] void fail(int code, const std::string& message) {
  std::cerr << "hatchlight ctl: " << message << "\n";
  throw CLI::RuntimeError(code);
}

// Writes `bytes` to a temporary file beside `path` and renames it over `path`, so a reader
// never sees a half-written screenshot.
void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::string temp = (dir / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0)
    fail(kExitErrorReply, "cannot create a file in " + dir.string() + ": " + std::strerror(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  const bool ok = written == bytes.size() && fchmod(fd, 0644) == 0 && fsync(fd) == 0;
  const int saved_errno = errno;
  ::close(fd);
  if (!ok || std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(ok ? errno : saved_errno);
    std::remove(temp.c_str());
    fail(kExitErrorReply, "cannot write " + path.string() + ": " + reason);
  }
}

bool looks_like_png(std::span<const std::uint8_t> bytes) {
  static constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'P',  'N',  'G',
                                                             '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= kSignature.size() &&
         std::equal(kSignature.begin(), kSignature.end(), bytes.begin());
}

// Sends one request and returns the renderer's answer; exits on no server or an error reply.
control::Response exchange(const CtlOptions& options, Request request) {
  request.seq = 1;
  request.t_ns = control::monotonic_ns();
  control::ControlClient client(options.socket_path);
  if (control::Status connected = client.connect(); !connected) {
    fail(kExitNoServer, "no renderer: " + connected.error().message);
  }
  control::Result<control::Response> response =
      client.call(request, std::chrono::milliseconds(options.timeout_ms));
  if (!response) fail(kExitNoServer, response.error().message);
  const Reply& reply = response.value().reply;
  if (reply.kind == Reply::Kind::Error) {
    // seq 0: not an answer to our request but the renderer refusing or dropping us.
    const std::string what = reply.seq == request.seq ? "error: " : "the renderer refused: ";
    fail(kExitErrorReply, what + reply.error.field + ": " + reply.error.message);
  }
  return std::move(response).value();
}

void print_fields(const Reply& reply) {
  if (reply.fields.empty()) std::cout << "ok\n";
  for (const control::ReplyField& field : reply.fields) {
    std::cout << field.key << "=" << field.value << "\n";
  }
}

void run_set(const CtlOptions& options) {
  const std::vector<std::string_view> pairs(options.assignments.begin(), options.assignments.end());
  control::Result<Request> request = control::parse_set_arguments(pairs);
  if (!request) fail(kExitErrorReply, request.error().field + ": " + request.error().message);
  print_fields(exchange(options, std::move(request).value()).reply);
}

void run_get(const CtlOptions& options) {
  Request request{.command = Command::Get, .keys = options.keys};
  print_fields(exchange(options, std::move(request)).reply);
}

void run_status(const CtlOptions& options) {
  const Reply reply = exchange(options, Request{.command = Command::Status}).reply;
  if (options.json) {
    std::cout << status_json(reply.fields) << "\n";
  } else {
    print_fields(reply);
  }
}

void run_screenshot(const CtlOptions& options) {
  control::Response response = exchange(options, Request{.command = Command::Screenshot});
  if (response.reply.kind != Reply::Kind::Png || !looks_like_png(response.png)) {
    fail(kExitErrorReply, "the renderer did not answer with a PNG image");
  }
  write_file_atomically(options.screenshot_path, response.png);
  std::cout << "wrote " << options.screenshot_path << " (" << response.png.size() << " bytes)\n";
}

// The vocabulary, one key a line, tab-separated: key, type, range (or choices, '|'-separated),
// unit, default, help. Needs no renderer: the bash completion and the man page read it.
void run_keys() {
  for (const control::KeySpec& spec : control::vocabulary()) {
    std::cout << spec.key << '\t' << control::type_name(spec.type) << '\t'
              << control::describe_range(spec) << '\t' << spec.unit << '\t'
              << control::format_value(spec.default_value) << '\t' << spec.help << '\n';
  }
}

}  // namespace

void add_ctl_command(CLI::App& app) {
  auto options = std::make_shared<CtlOptions>();
  CLI::App* ctl = app.add_subcommand("ctl", "talk to a running renderer over its control socket");
  ctl->add_option("--socket", options->socket_path, "control socket path")
      ->capture_default_str()
      ->envname("HATCHLIGHT_SOCKET");
  ctl->add_option("--timeout-ms", options->timeout_ms, "how long to wait for the reply")
      ->capture_default_str()
      ->check(CLI::Range(1, 600000));
  ctl->require_subcommand(1);

  CLI::App* set = ctl->add_subcommand(
      "set", "set control values, e.g. light.azimuth=35; scene=NAME|PATH shows another scene");
  set->add_option("assignments", options->assignments, "KEY=VALUE pairs")->required();
  set->callback([options] { run_set(*options); });

  CLI::App* get = ctl->add_subcommand("get", "print control values");
  get->add_option("keys", options->keys, "control keys")->required();
  get->callback([options] { run_get(*options); });

  CLI::App* status = ctl->add_subcommand("status", "print the renderer's status");
  status->add_flag("--json", options->json, "print it as one JSON object (numbers as numbers)");
  status->callback([options] { run_status(*options); });

  CLI::App* screenshot = ctl->add_subcommand("screenshot", "save the next frame as PNG");
  screenshot->add_option("file", options->screenshot_path, "output PNG path")->required();
  screenshot->callback([options] { run_screenshot(*options); });

  CLI::App* keys = ctl->add_subcommand(
      "keys", "list the control keys (key, type, range, unit, default, help; tab-separated)");
  keys->callback(run_keys);

  add_ctl_room_command(*ctl);
}

}  // namespace hatchlight::app
