#include "inputd/room_publisher.h"

#include <random>

#include <spdlog/spdlog.h>

#include "control/room/room_payload.h"
#include "control/room/room_topics.h"

namespace hatchlight::inputd {

namespace {

namespace room = control::room;

room::LinkSettings link_settings(const room::MqttSettings& settings) {
  room::LinkSettings link;
  link.host = settings.host;
  link.port = settings.port;
  link.ca_file = settings.ca_file;
  link.username = settings.username;
  link.password = settings.password;
  link.client_id = "hatchlight-inputd-" + settings.exhibit + "-" + settings.name;
  link.keepalive_s = settings.keepalive_s;
  link.reconnect_max = std::chrono::milliseconds(static_cast<std::int64_t>(settings.reconnect_max_s * 1e3));
  return link;  // no subscriptions: the daemon only publishes
}

std::uint64_t random_session() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) ^ device();
}

}  // namespace

RoomPublisher::RoomPublisher(const room::MqttSettings& settings)
    : topic_(room::control_topic(settings.prefix, settings.exhibit)),
      origin_(settings.name),
      session_(random_session()),
      link_(link_settings(settings)) {
  spdlog::info("inputd: publishing the controls of exhibit '{}' to {} as origin '{}'", settings.exhibit,
               topic_, origin_);
}

void RoomPublisher::service(const std::vector<pollfd>& fds) {
  (void)link_.service(fds);  // subscribed to nothing: nothing arrives
}

void RoomPublisher::publish_state(const control::Update& state, std::uint64_t t_ns) {
  if (state.empty() || (published_ && state == last_state_)) return;
  room::ControlMessage message;
  message.origin = origin_;
  message.session = session_;
  message.request.seq = next_seq_++;
  message.request.t_ns = t_ns;
  message.request.command = control::Command::Set;
  message.request.assignments = state;
  link_.publish_retained(topic_, room::encode_control_payload(message));
  last_state_ = state;
  published_ = true;
}

}  // namespace hatchlight::inputd
