#pragma once
// The client side of the control socket, used by `hatchlight ctl` (blocking calls with a
// timeout) and by hatchlight-inputd (non-blocking: it polls fd() in its own loop).
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/protocol.h"
#include "control/util/result.h"
#include "control/util/unique_fd.h"

namespace hatchlight::control {

struct Response {
  Reply reply = {};
  std::vector<std::uint8_t> png = {};  // the payload when reply.kind == Reply::Kind::Png
};

class ControlClient {
 public:
  explicit ControlClient(std::string socket_path);

  // Connects (the socket stays non-blocking). Error field "socket" with the reason.
  Status connect();
  bool connected() const { return fd_.valid(); }
  void close();  // also forgets unsent requests and partial replies
  const std::string& path() const { return path_; }

  // Blocking use: send `request` and wait for the reply carrying its seq (replies to other
  // seqs are discarded), or an error with seq 0 (the server refused or dropped the connection:
  // too many clients, idle, backlog), which is returned as the reply. Error field "socket" on
  // I/O failure, "timeout" when none came.
  Result<Response> call(const Request& request, std::chrono::milliseconds timeout);

  // Non-blocking use. queue() appends a request to the send buffer and writes what it can;
  // the caller polls fd() for POLLIN (and POLLOUT while wants_write()) and calls on_ready().
  // Any error means the connection is closed; reconnect and resend the full state.
  Status queue(const Request& request);
  bool wants_write() const { return !output_.empty(); }
  int fd() const { return fd_.get(); }
  // Writes pending bytes and reads every complete reply now available.
  Result<std::vector<Response>> on_ready(short revents);

 private:
  Status fail(std::string message);  // closes the connection, error field "socket"
  Status flush();
  // Reads everything available; `closed` is set when the server hung up.
  Status read_available(bool& closed);
  // Splits what has been read into responses (header lines and png payloads).
  Result<std::vector<Response>> take_responses();

  std::string path_;
  UniqueFd fd_;
  std::string output_;                     // encoded requests not yet written
  std::string input_;                      // bytes read, not yet a complete response
  std::optional<Reply> awaiting_payload_;  // a png header whose payload is still arriving
};

}  // namespace hatchlight::control
