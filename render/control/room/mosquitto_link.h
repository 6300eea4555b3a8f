#pragma once
// One MQTT connection (libmosquitto) that lives inside its owner's poll() loop: no threads.
// The owner appends the link's socket to its pollfd list, polls, and calls service(); the link
// reads, writes, pings (keepalive), and reconnects with exponential backoff when the broker
// goes away. This header does not include mosquitto.h; without libmosquitto at build time the
// constructor throws (mosquitto_link_absent.cpp).
//
// Bounded memory, whatever the broker does: per topic at most one publish is in flight and one
// waits (a newer payload replaces the waiting one: updates are absolute); received messages are
// handed out on every service() and larger ones than `max_payload_bytes` are cut short there.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <poll.h>

#include "control/room/mqtt_settings.h"

namespace hatchlight::control::room {

struct LinkSettings {
  std::string host = "localhost";
  int port = 1883;
  std::string ca_file;   // non-empty: TLS, broker certificate verified against it
  std::string username;  // empty: anonymous
  std::string password;  // never logged
  std::string client_id;
  int keepalive_s = 30;
  struct Will {
    std::string topic;
    std::string payload;
  };
  std::optional<Will> will;                // retained, QoS 1: the broker publishes it if we vanish
  std::vector<std::string> subscriptions;  // QoS 1, (re)subscribed on every connect
  std::chrono::milliseconds reconnect_min{250};
  std::chrono::milliseconds reconnect_max{10000};
  std::size_t max_payload_bytes = 8192;  // received payloads are truncated to this + 1 byte
};

// The broker, credentials, keepalive and backoff of `settings`, as `client_id`; the caller
// adds its will, subscriptions and payload limit.
inline LinkSettings link_settings_for(const MqttSettings& settings, std::string client_id) {
  LinkSettings link;
  link.host = settings.host;
  link.port = settings.port;
  link.ca_file = settings.ca_file;
  link.username = settings.username;
  link.password = settings.password;
  link.client_id = std::move(client_id);
  link.keepalive_s = settings.keepalive_s;
  link.reconnect_max =
      std::chrono::milliseconds(static_cast<std::int64_t>(settings.reconnect_max_s * 1e3));
  return link;
}

struct InboundMessage {
  std::string topic;
  std::string payload;            // at most max_payload_bytes + 1 bytes
  std::size_t payload_bytes = 0;  // as received
  bool retained = false;          // the broker's stored copy, sent because we subscribed
};

class MosquittoLink {
 public:
  // Starts connecting at once (non-blocking). Throws std::runtime_error when libmosquitto is
  // missing from this build or rejects the settings (e.g. an unreadable CA file).
  explicit MosquittoLink(LinkSettings settings);
  ~MosquittoLink();  // disconnects without waiting
  MosquittoLink(const MosquittoLink&) = delete;
  MosquittoLink& operator=(const MosquittoLink&) = delete;

  // Appends the broker socket (POLLIN, POLLOUT while output is pending), or nothing while
  // disconnected; remembers where, for service().
  void append_poll_fds(std::vector<pollfd>& fds);
  // Handles our entry of `fds` (as filled by the last append_poll_fds and polled), keepalive
  // and reconnect deadlines; returns the messages that arrived.
  std::vector<InboundMessage> service(const std::vector<pollfd>& fds);
  // Until the next reconnect attempt or keepalive duty; -1: nothing due.
  int poll_timeout_ms() const;

  // QoS 1, retained. Sent now if connected and nothing is in flight on `topic`, else kept as
  // the topic's waiting payload. The last payload of each topic is sent again on reconnect
  // (the broker may have lost its retained copy).
  void publish_retained(const std::string& topic, std::string payload);
  // QoS 1, not retained: only the subscribers connected now get it (a command, not a state
  // for later subscribers); otherwise as publish_retained.
  void publish_live(const std::string& topic, std::string payload);
  // Nothing waiting or in flight: every publish acknowledged.
  bool idle() const;
  bool connected() const;
  // "connected", "connecting" or "retrying" (broker unreachable, backing off).
  const char* state_name() const;
  std::uint64_t reconnects() const;  // connections made after the first

  // Publishes `payload` on `topic` (retained), waits up to `timeout` for the broker's ack, then
  // disconnects cleanly (the will is not sent). For a clean shutdown.
  void close(const std::string& topic, const std::string& payload,
             std::chrono::milliseconds timeout);

  struct Impl;

 private:
  void publish(const std::string& topic, std::string payload, bool retained);

  std::unique_ptr<Impl> impl_;
};

}  // namespace hatchlight::control::room
