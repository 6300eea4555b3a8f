#include "inputd/input_daemon.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <set>
#include <stdexcept>
#include <span>
#include <vector>

#include <poll.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "control/util/monotonic_clock.h"

namespace hatchlight::inputd {

namespace {

std::uint64_t to_ns(std::chrono::nanoseconds duration) {
  return static_cast<std::uint64_t>(duration.count());
}

// "1 s", "0.5 s": a back-off as a person reads it.
std::string seconds(std::chrono::milliseconds duration) {
  return fmt::format("{:g} s", static_cast<double>(duration.count()) / 1e3);
}

}  // namespace

InputDaemon::InputDaemon(mapping::Mapping mapping, std::optional<sim::Timeline> timeline,
                         DaemonOptions options, std::unique_ptr<LiveInputs> live)
    : mapping_(std::move(mapping)),
      options_(std::move(options)),
      client_(options_.socket_path),
      live_(std::move(live)),
      long_press_(to_ns(options_.long_press)),
      timeline_start_ns_(control::monotonic_ns()),
      backoff_(options_.reconnect_min),
      refusal_backoff_(options_.refusal_backoff_min),
      link_(control::RateLimiter::one_per(options_.request_interval, 0)) {
  if (timeline) {
    std::set<std::string> unmapped;
    for (const sim::TimelineEvent& event : timeline->events) {
      if (!mapping_.maps(event.event.input) && unmapped.insert(event.event.input).second) {
        spdlog::warn("{}:{}: input '{}' is not in the mapping; its events do nothing",
                     timeline->file, event.line, event.event.input);
      }
    }
    player_.emplace(std::move(*timeline));
  }
  if (options_.room.enabled) {
    room_ = std::make_unique<RoomPublisher>(options_.room);
    room_->publish_state(mapping_.full_state(), 0);  // no input caused it: t_ns 0
  }
#ifdef HATCHLIGHT_HAVE_LIBLO
  if (options_.osc.enabled) {
    auto osc = OscControl::open(options_.osc);
    if (!osc) throw std::runtime_error(osc.error().field + ": " + osc.error().message);
    osc_ = std::move(osc).value();
  }
#endif
}

bool InputDaemon::finished() const {
  const bool socket_done =
      !options_.local_socket ||
      (client_.connected() && link_.last_sent_seq != 0 &&
       link_.last_acked_seq >= link_.last_sent_seq && !link_.pending.pending());
  return player_ && !options_.loop && player_->finished() && socket_done &&
         (!room_ || room_->idle());
}

void InputDaemon::step(std::chrono::milliseconds max_wait) {
  std::uint64_t now = control::monotonic_ns();
  if (options_.local_socket && !client_.connected() && now >= next_connect_ns_) try_connect(now);

  // Entry 0 is the control socket (fd -1 while disconnected: poll() skips it), then devices.
  std::vector<pollfd> fds{{-1, 0, 0}};
  if (client_.connected()) {
    fds[0] = {client_.fd(), static_cast<short>(POLLIN | (client_.wants_write() ? POLLOUT : 0)), 0};
  }
  if (live_) live_->append_poll_fds(fds);
  const std::size_t devices_end = fds.size();
  if (room_) room_->append_poll_fds(fds);
#ifdef HATCHLIGHT_HAVE_LIBLO
  const std::size_t osc_entry = fds.size();
  if (osc_) osc_->append_poll_fd(fds);
#endif
  int timeout_ms = poll_timeout_ms(now, max_wait);
  if (const int room_ms = room_ ? room_->poll_timeout_ms() : -1; room_ms >= 0)
    timeout_ms = std::min(timeout_ms, room_ms);
  const int ready = poll(fds.data(), fds.size(), timeout_ms);
  if (ready < 0 && errno != EINTR) spdlog::warn("inputd: poll: {}", std::strerror(errno));
  now = control::monotonic_ns();
  if (ready > 0 && fds[0].revents != 0) read_replies(fds[0].revents, now);
  std::vector<mapping::TimedInput> inputs = due_timeline_inputs(now);
  if (live_) {
    if (ready < 0)
      for (pollfd& entry : fds) entry.revents = 0;
    for (mapping::TimedInput& input :
         live_->service(std::span<const pollfd>(fds).subspan(1, devices_end - 1),
                        static_cast<std::int64_t>(now))) {
      inputs.push_back(std::move(input));
    }
  }
  if (room_) {
    if (ready < 0)
      for (pollfd& entry : fds) entry.revents = 0;
    room_->service(fds);
  }
#ifdef HATCHLIGHT_HAVE_LIBLO
  if (osc_ && ready > 0) {
    // Made here, not kept: they point at this daemon, which may have moved since it was built.
    osc_->service(fds[osc_entry], now,
                  {.assign = [this](const control::Update& update,
                                    std::uint64_t t_ns) { assign(update, t_ns); },
                   .value = [this](const std::string& key) -> std::optional<control::Value> {
                     for (const control::Assignment& current : mapping_.full_state()) {
                       if (current.key == key) return current.value;
                     }
                     return std::nullopt;
                   },
                   .status = [this] { return status_fields(); }});
  }
#endif
  deliver(std::move(inputs), now);
  send_due(now);
}

int InputDaemon::poll_timeout_ms(std::uint64_t now_ns, std::chrono::milliseconds max_wait) const {
  std::uint64_t wait_ns = to_ns(max_wait);
  if (player_ && !quiet_) {
    if (std::optional<std::chrono::nanoseconds> next = player_->next_at()) {
      const std::uint64_t due = timeline_start_ns_ + to_ns(*next);
      wait_ns = std::min(wait_ns, due > now_ns ? due - now_ns : 0);
    } else if (options_.loop) {
      const std::uint64_t restart =
          timeline_start_ns_ + to_ns(player_->duration()) + to_ns(options_.loop_pause);
      wait_ns = std::min(wait_ns, restart > now_ns ? restart - now_ns : 0);
    }
  }
  if (options_.local_socket && !client_.connected()) {
    wait_ns = std::min(wait_ns, next_connect_ns_ > now_ns ? next_connect_ns_ - now_ns : 0);
  }
  // The next request (something pending, else the heartbeat), never before its turn. At the
  // in-flight cap there is no deadline: the replies wake us.
  if (client_.connected() && link_.in_flight < kMaxRequestsInFlight) {
    std::uint64_t due = link_.last_request_ns + to_ns(options_.heartbeat);
    if (link_.pending.pending() || link_.reported_devices != devices()) due = now_ns;
    due = std::max(due, now_ns + link_.pace.wait_ns(now_ns));
    wait_ns = std::min(wait_ns, due - now_ns);
  }
  for (std::optional<std::int64_t> deadline :
       {live_ ? live_->next_deadline_ns() : std::nullopt, long_press_.next_deadline_ns()}) {
    if (!deadline) continue;
    const auto due = static_cast<std::uint64_t>(std::max<std::int64_t>(*deadline, 0));
    wait_ns = std::min(wait_ns, due > now_ns ? due - now_ns : 0);
  }
  // Round up so we do not wake a little early and spin.
  return static_cast<int>((wait_ns + 999'999) / 1'000'000);
}

void InputDaemon::try_connect(std::uint64_t now_ns) {
  if (control::Status connected = client_.connect(); !connected) {
    if (!warned_absent_) {
      spdlog::warn("inputd: renderer not reachable ({}); retrying", connected.error().message);
      warned_absent_ = true;
    }
    next_connect_ns_ = now_ns + to_ns(backoff_);
    backoff_ = std::min(backoff_ * 2, options_.reconnect_max);
    return;
  }
  // "connected" is said once the renderer answers: it may still refuse the connection.
  spdlog::debug("inputd: connecting to {}", client_.path());
  warned_absent_ = false;
  backoff_ = options_.reconnect_min;
  link_ = Connection(control::RateLimiter::one_per(options_.request_interval, now_ns));
  link_.last_request_ns = now_ns;
  // The full state first; no input caused it, so it carries t_ns 0.
  link_.pending.changed(mapping_.full_state(), 0);
  send_due(now_ns);
}

void InputDaemon::lost_connection(const std::string& why, std::uint64_t now_ns) {
  client_.close();
  link_.pending.clear();
  // Quiet only on the renderer's word: the next one (perhaps older, without power) says anew.
  follow_renderer_power({{"power", "on"}}, now_ns);
  if (link_.refusal || !link_.answered) {
    refused(why, now_ns);
    return;
  }
  spdlog::warn("inputd: lost the renderer ({}); reconnecting", why);
  next_connect_ns_ = now_ns + to_ns(options_.reconnect_min);
}

void InputDaemon::refused(const std::string& why, std::uint64_t now_ns) {
  ++refusals_;
  const std::string reason =
      link_.refusal ? fmt::format("the renderer refused the connection ({}: {})",
                                  link_.refusal->field, link_.refusal->message)
                    : fmt::format("the renderer closed the connection before answering ({})", why);
  const std::string line =
      fmt::format("inputd: {}; retrying in {}", reason, seconds(refusal_backoff_));
  if (reason != last_refusal_) {
    spdlog::warn("{}", line);
    last_refusal_ = reason;
  } else {
    spdlog::debug("{}", line);
  }
  next_connect_ns_ = now_ns + to_ns(refusal_backoff_);
  refusal_backoff_ = std::min(refusal_backoff_ * 2, options_.refusal_backoff_max);
}

std::vector<control::DevicePresence> InputDaemon::devices() const {
  std::vector<control::DevicePresence> devices =
      live_ ? live_->devices() : std::vector<control::DevicePresence>{};
  if (player_) devices.push_back({"sim.timeline", true});
  return devices;
}

bool InputDaemon::may_send(std::uint64_t now_ns) const {
  return client_.connected() && link_.in_flight < kMaxRequestsInFlight &&
         link_.pace.wait_ns(now_ns) == 0;
}

bool InputDaemon::devices_due(const std::vector<control::DevicePresence>& present,
                              std::uint64_t now_ns) const {
  return link_.reported_devices != present ||
         now_ns >= link_.last_request_ns + to_ns(options_.heartbeat);
}

void InputDaemon::send_due(std::uint64_t now_ns) {
  if (!may_send(now_ns)) return;
  const bool set_due = link_.pending.pending();
  std::vector<control::DevicePresence> present = devices();
  const bool report_due = devices_due(present, now_ns);
  if (!set_due && !report_due) return;
  link_.pace.allow(now_ns);
  if (set_due) {
    UpdateCoalescer::Set set = link_.pending.take(mapping_.full_state(), next_seq_);
    if (!send({.t_ns = set.t_ns,
               .command = control::Command::Set,
               .assignments = std::move(set.assignments)},
              now_ns)) {
      return;
    }
  }
  if (report_due) {
    link_.reported_devices = present;
    link_.devices_seq = next_seq_;
    if (link_.devices_without_reasons) {
      for (control::DevicePresence& device : present) device.absent_reason.clear();
    }
    send({.command = control::Command::Devices, .devices = std::move(present)}, now_ns);
  }
}

bool InputDaemon::send(control::Request request, std::uint64_t now_ns) {
  request.seq = next_seq_++;
  if (control::Status queued = client_.queue(request); !queued) {
    lost_connection(queued.error().message, now_ns);
    return false;
  }
  link_.last_sent_seq = request.seq;
  link_.last_request_ns = now_ns;
  ++link_.in_flight;
  return true;
}

void InputDaemon::read_replies(short revents, std::uint64_t now_ns) {
  control::Result<std::vector<control::Response>> responses = client_.on_ready(revents);
  if (!responses) {
    lost_connection(responses.error().message, now_ns);
    return;
  }
  for (const control::Response& response : responses.value()) {
    const control::Reply& reply = response.reply;
    if (reply.kind == control::Reply::Kind::Ok) follow_renderer_power(reply.fields, now_ns);
    if (reply.kind == control::Reply::Kind::Ok && reply.seq == 0) continue;  // a notice
    if (link_.in_flight > 0) --link_.in_flight;
    const bool error = reply.kind == control::Reply::Kind::Error;
    // seq 0: about no request of ours; the renderer says why before it closes the connection.
    if (error && reply.seq == 0) link_.refusal = reply.error;
    if (error && reply.seq == 0 && !link_.answered) continue;
    if (!link_.answered) {
      spdlog::info("inputd: connected to {}", client_.path());
      link_.answered = true;
      refusal_backoff_ = options_.refusal_backoff_min;
      last_refusal_.clear();
    }
    const bool rate = error && reply.error.field == "rate";
    link_.pending.answered(reply.seq, rate);
    if (rate) {
      ++rate_limited_;  // its keys are pending again; a refused devices report goes again too
      if (reply.seq == link_.devices_seq) link_.reported_devices.reset();
      spdlog::debug("inputd: the renderer's rate limit refused message {}; sending it again",
                    reply.seq);
    } else if (error && reply.seq == link_.devices_seq && !link_.devices_without_reasons) {
      // A renderer older than absence reasons: the same report again without them.
      spdlog::info(
          "inputd: the renderer refused the devices report ({}: {}); reporting "
          "without why devices are absent",
          reply.error.field, reply.error.message);
      link_.devices_without_reasons = true;
      link_.reported_devices.reset();
    } else if (error) {
      ++rejected_;
      spdlog::error("inputd: renderer rejected message {}: {}: {}", reply.seq, reply.error.field,
                    reply.error.message);
    }
    link_.last_acked_seq = std::max(link_.last_acked_seq, reply.seq);
  }
  if (!client_.connected()) lost_connection("connection closed by the renderer", now_ns);
}

void InputDaemon::assign(const control::Update& update, std::uint64_t t_ns) {
  const control::Update changed = mapping_.assign(update);
  if (changed.empty()) return;
  link_.pending.changed(changed, t_ns);
  if (room_) room_->publish_state(mapping_.full_state(), t_ns);
}

std::vector<std::string> InputDaemon::status_fields() const {
  std::vector<std::string> fields{
      fmt::format("renderer={}", client_.connected() && link_.answered ? "connected" : "absent")};
#ifdef HATCHLIGHT_HAVE_LIBLO
  if (osc_) fields.push_back(fmt::format("osc_rejected={}", osc_->rejected()));
#endif
  for (const control::DevicePresence& device : devices()) {
    fields.push_back(fmt::format("{}={}", device.name, device.connected ? "present" : "absent"));
  }
  return fields;
}

void InputDaemon::follow_renderer_power(const std::vector<control::ReplyField>& fields,
                                        std::uint64_t now_ns) {
  for (const control::ReplyField& field : fields) {
    if (field.key != "power" || (field.value == "off") == quiet_) continue;
    quiet_ = !quiet_;
    if (quiet_) {
      quiet_since_ns_ = now_ns;
      spdlog::info("inputd: the renderer's display is off: inputs are dropped{}",
                   player_ ? ", the timeline waits" : "");
    } else {
      timeline_start_ns_ += now_ns - quiet_since_ns_;  // it goes on where it stopped
      spdlog::info("inputd: the renderer's display is on: inputs count again");
    }
    if (live_) live_->set_quiet(quiet_, static_cast<std::int64_t>(now_ns));
  }
}

std::vector<mapping::TimedInput> InputDaemon::due_timeline_inputs(std::uint64_t now_ns) {
  if (!player_ || quiet_) return {};
  if (player_->finished() && options_.loop) {
    const std::uint64_t restart =
        timeline_start_ns_ + to_ns(player_->duration()) + to_ns(options_.loop_pause);
    if (now_ns < restart) return {};
    timeline_start_ns_ = restart;
    player_->rewind();
  }
  if (now_ns < timeline_start_ns_) return {};
  std::vector<mapping::TimedInput> inputs;
  for (sim::TimelineEvent& event :
       player_->due(std::chrono::nanoseconds(now_ns - timeline_start_ns_))) {
    inputs.push_back(
        {static_cast<std::int64_t>(timeline_start_ns_ + to_ns(event.at)), std::move(event.event)});
  }
  return inputs;
}

void InputDaemon::deliver(std::vector<mapping::TimedInput> inputs, std::uint64_t now_ns) {
  for (const mapping::TimedInput& input : inputs) long_press_.observe(input);
  for (mapping::TimedInput& held : long_press_.advance_to(static_cast<std::int64_t>(now_ns))) {
    inputs.push_back(std::move(held));
  }
  if (inputs.empty()) return;
  std::int64_t oldest_ns = inputs.front().t_ns;
  for (const mapping::TimedInput& input : inputs) {
    // A set's time is its oldest input's, so measured latency is the worst case.
    link_.pending.changed(mapping_.apply(input.event),
                          static_cast<std::uint64_t>(std::max<std::int64_t>(input.t_ns, 1)));
    oldest_ns = std::min(oldest_ns, input.t_ns);
  }
  if (room_) {
    room_->publish_state(mapping_.full_state(),
                         static_cast<std::uint64_t>(std::max<std::int64_t>(oldest_ns, 1)));
  }
}

}  // namespace hatchlight::inputd
