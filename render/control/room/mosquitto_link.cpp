// The libmosquitto backend of MosquittoLink: the only file that includes mosquitto.h.
#include "control/room/mosquitto_link.h"

#include <arpa/inet.h>
#include <mosquitto.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "control/util/monotonic_clock.h"

namespace hatchlight::control::room {

namespace {

constexpr int kQosAtLeastOnce = 1;
constexpr std::uint64_t kNsPerMs = 1'000'000;
// A TCP or TLS connect that has not got a CONNACK by then is given up and retried.
constexpr std::uint64_t kConnectTimeoutNs = 10'000 * kNsPerMs;
// Incoming messages kept between two service() calls; the oldest go first (updates are absolute).
constexpr std::size_t kMaxInbox = 1024;
// mosquitto_loop_read() reads what one recv() returns; a few calls drain what TLS buffered.
constexpr int kReadsPerService = 16;

std::once_flag library_initialised;

bool numeric_address(const std::string& host) {
  unsigned char address[sizeof(in6_addr)];
  return inet_pton(AF_INET, host.c_str(), address) == 1 ||
         inet_pton(AF_INET6, host.c_str(), address) == 1;
}

}  // namespace

struct MosquittoLink::Impl {
  enum class State { Retrying, Connecting, Connected };
  struct TopicOut {
    std::optional<std::string> waiting;
    std::optional<std::string> last;  // last payload handed to the broker
    std::optional<int> in_flight_mid;
    bool retained = true;  // the broker keeps the last payload for later subscribers
  };

  LinkSettings settings;
  mosquitto* mosq = nullptr;
  State state = State::Retrying;
  bool attempted = false;
  bool ever_connected = false;
  std::uint64_t next_attempt_ns = 0;
  std::uint64_t connecting_since_ns = 0;
  std::chrono::milliseconds backoff;
  std::minstd_rand jitter;
  std::uint64_t failed_attempts = 0;
  std::uint64_t reconnects = 0;
  int fd_index = -1;
  std::map<std::string, TopicOut> topics;
  std::vector<InboundMessage> inbox;
  std::size_t dropped = 0;
  bool warned_refused = false;

  std::string where() const { return settings.host + ":" + std::to_string(settings.port); }

  void attempt(std::uint64_t now_ns) {
    const int rc = attempted ? mosquitto_reconnect_async(mosq)
                             : mosquitto_connect_async(mosq, settings.host.c_str(), settings.port,
                                                       settings.keepalive_s);
    attempted = true;
    if (rc != MOSQ_ERR_SUCCESS) {
      failed(rc == MOSQ_ERR_ERRNO ? std::strerror(errno) : mosquitto_strerror(rc), now_ns);
      return;
    }
    state = State::Connecting;
    connecting_since_ns = now_ns;
  }

  // The connection is gone or never came: back off, then try again.
  void failed(const std::string& why, std::uint64_t now_ns) {
    if (state == State::Connected) {
      spdlog::warn("mqtt: lost the broker {} ({}); keeping the last state, reconnecting", where(),
                   why);
    } else if (failed_attempts == 0) {
      spdlog::warn("mqtt: broker {} unreachable ({}); retrying with backoff up to {} s", where(),
                   why, double(settings.reconnect_max.count()) / 1e3);
    } else {
      spdlog::debug("mqtt: broker {} unreachable ({})", where(), why);
    }
    if (mosquitto_socket(mosq) >= 0) mosquitto_disconnect(mosq);
    state = State::Retrying;
    ++failed_attempts;
    for (auto& [topic, out] : topics) out.in_flight_mid.reset();  // resent from `last` on connect
    std::uniform_real_distribution<double> spread(0.75, 1.25);    // kiosks do not retry in step
    next_attempt_ns =
        now_ns + static_cast<std::uint64_t>(double(backoff.count()) * spread(jitter)) * kNsPerMs;
    backoff = std::min(backoff * 2, settings.reconnect_max);
  }

  void send(const std::string& topic, TopicOut& out, std::string payload) {
    int mid = 0;
    const int rc = mosquitto_publish(mosq, &mid, topic.c_str(), static_cast<int>(payload.size()),
                                     payload.data(), kQosAtLeastOnce, out.retained);
    if (rc != MOSQ_ERR_SUCCESS) {
      out.waiting = std::move(payload);
      return;
    }
    out.in_flight_mid = mid;
    out.waiting.reset();
    out.last = std::move(payload);
  }

  void on_connect(int rc) {
    if (rc != 0) {
      // e.g. "Connection Refused: not authorised." — the credentials themselves are never logged.
      // Once per outage: the retries every reconnect_max would otherwise fill the journal.
      if (!warned_refused) {
        spdlog::error("mqtt: broker {} refused the connection: {}", where(),
                      mosquitto_connack_string(rc));
      }
      warned_refused = true;
      return;  // the broker closes the socket; the next read fails and we back off
    }
    warned_refused = false;
    if (ever_connected) {
      ++reconnects;
      spdlog::info("mqtt: reconnected to {} after {} failed attempt(s)", where(), failed_attempts);
    } else {
      spdlog::info("mqtt: connected to {} as {}{}", where(), settings.client_id,
                   settings.ca_file.empty() ? "" : " (TLS)");
    }
    ever_connected = true;
    state = State::Connected;
    failed_attempts = 0;
    backoff = settings.reconnect_min;
    for (const std::string& filter : settings.subscriptions) {
      mosquitto_subscribe(mosq, nullptr, filter.c_str(), kQosAtLeastOnce);
    }
    for (auto& [topic, out] : topics) {
      std::optional<std::string> payload = out.waiting ? out.waiting : out.last;
      if (payload) send(topic, out, std::move(*payload));
    }
  }

  void on_publish(int mid) {
    for (auto& [topic, out] : topics) {
      if (out.in_flight_mid != mid) continue;
      out.in_flight_mid.reset();
      if (out.waiting) send(topic, out, std::move(*out.waiting));
      return;
    }
  }

  void on_message(const mosquitto_message& message) {
    if (inbox.size() >= kMaxInbox) {
      inbox.erase(inbox.begin());
      ++dropped;
    }
    const std::size_t bytes =
        message.payloadlen > 0 ? static_cast<std::size_t>(message.payloadlen) : 0;
    const std::size_t kept = std::min(bytes, settings.max_payload_bytes + 1);
    inbox.push_back({message.topic ? message.topic : "",
                     std::string(static_cast<const char*>(message.payload), kept), bytes,
                     message.retain});
  }
};

MosquittoLink::MosquittoLink(LinkSettings settings) : impl_(std::make_unique<Impl>()) {
  std::call_once(library_initialised, [] { mosquitto_lib_init(); });
  Impl& impl = *impl_;
  impl.settings = std::move(settings);
  impl.backoff = impl.settings.reconnect_min;
  impl.jitter.seed(static_cast<unsigned>(std::hash<std::string>{}(impl.settings.client_id)));
  // libmosquitto resolves the name on every (re)connect with a blocking getaddrinfo().
  if (!numeric_address(impl.settings.host) && impl.settings.host != "localhost") {
    spdlog::warn(
        "mqtt: host '{}' is a name: every reconnect looks it up, and the loop waits while DNS is "
        "slow; an IP address avoids that",
        impl.settings.host);
  }
  impl.mosq = mosquitto_new(impl.settings.client_id.c_str(), true, &impl);
  if (!impl.mosq)
    throw std::runtime_error("mqtt: cannot create a client: " + std::string(std::strerror(errno)));
  mosquitto_int_option(impl.mosq, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
  auto check = [&](int rc, const char* what) {
    if (rc != MOSQ_ERR_SUCCESS) {
      mosquitto_destroy(impl.mosq);
      throw std::runtime_error(std::string("mqtt: ") + what + ": " + mosquitto_strerror(rc));
    }
  };
  if (impl.settings.will) {
    const LinkSettings::Will& will = *impl.settings.will;
    check(mosquitto_will_set(impl.mosq, will.topic.c_str(), static_cast<int>(will.payload.size()),
                             will.payload.data(), kQosAtLeastOnce, true),
          "last will");
  }
  if (!impl.settings.username.empty()) {
    check(mosquitto_username_pw_set(
              impl.mosq, impl.settings.username.c_str(),
              impl.settings.password.empty() ? nullptr : impl.settings.password.c_str()),
          "credentials");
  }
  if (!impl.settings.ca_file.empty()) {
    check(mosquitto_tls_set(impl.mosq, impl.settings.ca_file.c_str(), nullptr, nullptr, nullptr,
                            nullptr),
          ("TLS with CA file " + impl.settings.ca_file).c_str());
  }
  mosquitto_connect_callback_set(
      impl.mosq, [](mosquitto*, void* obj, int rc) { static_cast<Impl*>(obj)->on_connect(rc); });
  mosquitto_publish_callback_set(
      impl.mosq, [](mosquitto*, void* obj, int mid) { static_cast<Impl*>(obj)->on_publish(mid); });
  mosquitto_message_callback_set(impl.mosq,
                                 [](mosquitto*, void* obj, const mosquitto_message* message) {
                                   static_cast<Impl*>(obj)->on_message(*message);
                                 });
  impl.attempt(monotonic_ns());
}

MosquittoLink::~MosquittoLink() {
  if (impl_ && impl_->mosq) mosquitto_destroy(impl_->mosq);
}

void MosquittoLink::append_poll_fds(std::vector<pollfd>& fds) {
  impl_->fd_index = -1;
  const int fd = impl_->state == Impl::State::Retrying ? -1 : mosquitto_socket(impl_->mosq);
  if (fd < 0) return;
  const bool write = mosquitto_want_write(impl_->mosq) || impl_->state == Impl::State::Connecting;
  impl_->fd_index = static_cast<int>(fds.size());
  fds.push_back({fd, static_cast<short>(POLLIN | (write ? POLLOUT : 0)), 0});
}

std::vector<InboundMessage> MosquittoLink::service(const std::vector<pollfd>& fds) {
  Impl& impl = *impl_;
  std::uint64_t now = monotonic_ns();
  const int index = impl.fd_index;
  impl.fd_index = -1;
  if (impl.state != Impl::State::Retrying && index >= 0 &&
      static_cast<std::size_t>(index) < fds.size() &&
      fds[static_cast<std::size_t>(index)].fd == mosquitto_socket(impl.mosq)) {
    const short revents = fds[static_cast<std::size_t>(index)].revents;
    int rc = MOSQ_ERR_SUCCESS;
    if (revents & (POLLIN | POLLHUP | POLLERR)) {
      for (int i = 0;
           i < kReadsPerService && rc == MOSQ_ERR_SUCCESS && mosquitto_socket(impl.mosq) >= 0;
           ++i) {
        rc = mosquitto_loop_read(impl.mosq, 1);
      }
    }
    if (rc == MOSQ_ERR_SUCCESS && (revents & POLLOUT)) rc = mosquitto_loop_write(impl.mosq, 1);
    if (rc != MOSQ_ERR_SUCCESS) {
      impl.failed(rc == MOSQ_ERR_ERRNO ? std::strerror(errno) : mosquitto_strerror(rc), now);
    }
  }
  now = monotonic_ns();
  if (impl.state == Impl::State::Connected) {
    const int rc = mosquitto_loop_misc(impl.mosq);  // keepalive ping, ping timeout
    if (rc != MOSQ_ERR_SUCCESS || mosquitto_socket(impl.mosq) < 0) {
      impl.failed(rc != MOSQ_ERR_SUCCESS ? mosquitto_strerror(rc) : "connection closed", now);
    } else if (mosquitto_want_write(impl.mosq)) {
      mosquitto_loop_write(impl.mosq, 1);  // what the callbacks queued, without waiting a poll
    }
  } else if (impl.state == Impl::State::Connecting) {
    if (mosquitto_socket(impl.mosq) < 0) {
      impl.failed("connection closed", now);
    } else if (now - impl.connecting_since_ns > kConnectTimeoutNs) {
      impl.failed("no answer within 10 s", now);
    }
  } else if (now >= impl.next_attempt_ns) {
    impl.attempt(now);
  }
  if (impl.dropped > 0) {
    spdlog::warn("mqtt: {} message(s) dropped unread (more than {} between two loop turns)",
                 impl.dropped, kMaxInbox);
    impl.dropped = 0;
  }
  return std::exchange(impl.inbox, {});
}

int MosquittoLink::poll_timeout_ms() const {
  const Impl& impl = *impl_;
  const std::uint64_t now = monotonic_ns();
  switch (impl.state) {
    case Impl::State::Retrying:
      return impl.next_attempt_ns > now
                 ? static_cast<int>((impl.next_attempt_ns - now + kNsPerMs - 1) / kNsPerMs)
                 : 0;
    case Impl::State::Connecting:
      return 100;  // to notice the connect timeout
    case Impl::State::Connected:
      return impl.settings.keepalive_s * 1000 / 4;
  }
  return -1;
}

void MosquittoLink::publish_retained(const std::string& topic, std::string payload) {
  publish(topic, std::move(payload), true);
}

void MosquittoLink::publish_live(const std::string& topic, std::string payload) {
  publish(topic, std::move(payload), false);
}

void MosquittoLink::publish(const std::string& topic, std::string payload, bool retained) {
  Impl& impl = *impl_;
  Impl::TopicOut& out = impl.topics[topic];
  out.retained = retained;
  if (impl.state != Impl::State::Connected || out.in_flight_mid) {
    out.waiting = std::move(payload);
    return;
  }
  impl.send(topic, out, std::move(payload));
  if (mosquitto_want_write(impl.mosq)) mosquitto_loop_write(impl.mosq, 1);
}

bool MosquittoLink::idle() const {
  for (const auto& [topic, out] : impl_->topics) {
    if (out.waiting || out.in_flight_mid) return false;
  }
  return true;
}

bool MosquittoLink::connected() const { return impl_->state == Impl::State::Connected; }

const char* MosquittoLink::state_name() const {
  switch (impl_->state) {
    case Impl::State::Retrying:
      return "retrying";
    case Impl::State::Connecting:
      return "connecting";
    case Impl::State::Connected:
      return "connected";
  }
  return "?";
}

std::uint64_t MosquittoLink::reconnects() const { return impl_->reconnects; }

void MosquittoLink::close(const std::string& topic, const std::string& payload,
                          std::chrono::milliseconds timeout) {
  Impl& impl = *impl_;
  if (impl.state != Impl::State::Connected) return;
  Impl::TopicOut& out = impl.topics[topic];
  out.waiting.reset();
  out.in_flight_mid.reset();
  impl.send(topic, out, payload);
  const std::uint64_t deadline =
      monotonic_ns() + static_cast<std::uint64_t>(timeout.count()) * kNsPerMs;
  while (out.in_flight_mid && impl.state == Impl::State::Connected && monotonic_ns() < deadline) {
    std::vector<pollfd> fds;
    append_poll_fds(fds);
    if (fds.empty()) break;
    poll(fds.data(), fds.size(), 50);
    service(fds);
  }
  mosquitto_disconnect(impl.mosq);
  if (mosquitto_socket(impl.mosq) >= 0) mosquitto_loop_write(impl.mosq, 1);
  impl.state = Impl::State::Retrying;
  impl.next_attempt_ns = UINT64_MAX;
}

}  // namespace hatchlight::control::room
