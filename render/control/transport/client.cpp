#include "control/transport/client.h"

#include <cerrno>
#include <cstring>

#include <poll.h>
#include <sys/socket.h>

#include "control/transport/unix_address.h"

namespace hatchlight::control {

ControlClient::ControlClient(std::string socket_path) : path_(std::move(socket_path)) {}

Status ControlClient::connect() {
  close();
  Result<sockaddr_un> address = unix_address(path_);
  if (!address) return address.error();
  fd_ = UniqueFd(socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd_.valid()) return fail(std::string("socket: ") + std::strerror(errno));
  if (::connect(fd_.get(), reinterpret_cast<const sockaddr*>(&address.value()),
                sizeof address.value()) != 0) {
    return fail("connect " + path_ + ": " + std::strerror(errno));
  }
  return success();
}

void ControlClient::close() {
  fd_.reset();
  output_.clear();
  input_.clear();
  awaiting_payload_.reset();
}

Status ControlClient::fail(std::string message) {
  close();
  return Error{"socket", std::move(message)};
}

Status ControlClient::queue(const Request& request) {
  if (!connected()) return Error{"socket", "not connected to " + path_};
  output_ += encode_request(request);
  output_ += '\n';
  return flush();
}

Status ControlClient::flush() {
  while (!output_.empty()) {
    const ssize_t n = send(fd_.get(), output_.data(), output_.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      output_.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    return fail("send: " + std::string(std::strerror(errno)));
  }
  return success();
}

Status ControlClient::read_available(bool& closed) {
  char buffer[65536];
  for (;;) {
    const ssize_t n = recv(fd_.get(), buffer, sizeof buffer, MSG_DONTWAIT);
    if (n > 0) {
      input_.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {
      closed = true;
      return success();
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return success();
    if (errno == ECONNRESET) {
      // A hang-up with our requests unread: what it sent before (its error line) still counts.
      closed = true;
      return success();
    }
    return fail("recv: " + std::string(std::strerror(errno)));
  }
}

Result<std::vector<Response>> ControlClient::take_responses() {
  std::vector<Response> responses;
  for (;;) {
    if (awaiting_payload_) {
      if (input_.size() < awaiting_payload_->png_bytes) break;
      const auto* bytes = reinterpret_cast<const std::uint8_t*>(input_.data());
      Response response{*awaiting_payload_, {bytes, bytes + awaiting_payload_->png_bytes}};
      input_.erase(0, awaiting_payload_->png_bytes);
      awaiting_payload_.reset();
      responses.push_back(std::move(response));
      continue;
    }
    const std::size_t newline = input_.find('\n');
    if (newline == std::string::npos) {
      if (input_.size() >= kMaxLineBytes) {
        Status failed = fail("reply line longer than " + std::to_string(kMaxLineBytes) + " bytes");
        return failed.error();
      }
      break;
    }
    Result<Reply> reply = parse_reply(std::string_view(input_).substr(0, newline));
    input_.erase(0, newline + 1);
    if (!reply) {
      Status failed =
          fail("malformed reply (" + reply.error().field + "): " + reply.error().message);
      return failed.error();
    }
    if (reply.value().kind == Reply::Kind::Png) {
      awaiting_payload_ = std::move(reply).value();
    } else {
      responses.push_back({std::move(reply).value(), {}});
    }
  }
  return responses;
}

Result<std::vector<Response>> ControlClient::on_ready(short revents) {
  if (!connected()) return Error{"socket", "not connected to " + path_};
  if (revents & POLLOUT) {
    if (Status flushed = flush(); !flushed) return flushed.error();
  }
  bool closed = false;
  if (revents & (POLLIN | POLLHUP | POLLERR)) {
    if (Status read = read_available(closed); !read) return read.error();
  }
  Result<std::vector<Response>> responses = take_responses();
  if (responses && closed) {
    // Hand over what arrived before the hang-up; the caller sees connected() == false.
    const bool nothing = responses.value().empty();
    Status failed = fail("connection closed by the server");
    if (nothing) return failed.error();
  }
  return responses;
}

Result<Response> ControlClient::call(const Request& request, std::chrono::milliseconds timeout) {
  if (Status queued = queue(request); !queued) return queued.error();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (connected()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd entry{fd_.get(), static_cast<short>(POLLIN | (wants_write() ? POLLOUT : 0)), 0};
    const int ready = poll(&entry, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno != EINTR)
      return fail("poll: " + std::string(std::strerror(errno))).error();
    if (ready <= 0) continue;
    Result<std::vector<Response>> responses = on_ready(entry.revents);
    if (!responses) return responses.error();
    for (Response& response : responses.value()) {
      // seq 0 errors are the server refusing the connection or an unreadable line.
      const bool refusal = response.reply.kind == Reply::Kind::Error && response.reply.seq == 0;
      if (response.reply.seq == request.seq || refusal) return std::move(response);
    }
  }
  if (!connected()) return Error{"socket", "connection closed by the server"};
  return Error{"timeout", "no reply within " + std::to_string(timeout.count()) + " ms"};
}

}  // namespace hatchlight::control
