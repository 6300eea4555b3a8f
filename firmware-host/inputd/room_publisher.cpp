#include "inputd/room_publisher.h"

#include <random>

#include <spdlog/spdlog.h>

#include "control/room/room_payload.h"
#include "control/room/room_topics.h"

namespace hatchlight::inputd {

namespace {

namespace room = control::room;

// No subscriptions: the daemon only publishes.
room::LinkSettings link_settings(const room::MqttSettings& settings) {
  return room::link_settings_for(settings,
                                 "hatchlight-inputd-" + settings.exhibit + "-" + settings.name);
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
  spdlog::info("inputd: publishing the controls of exhibit '{}' to {} as origin '{}'",
               settings.exhibit, topic_, origin_);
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
