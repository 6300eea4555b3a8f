#include "inputd/room_publisher.h"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "control/room/room_payload.h"
#include "control/room/room_topics.h"
#include "control/util/monotonic_clock.h"

namespace hatchlight::inputd {

namespace {

namespace room = control::room;

// No subscriptions: the daemon only publishes.
room::LinkSettings link_settings(const room::MqttSettings& settings) {
  return room::link_settings_for(settings,
                                 "hatchlight-inputd-" + settings.exhibit + "-" + settings.name);
}

}  // namespace

RoomPublisher::RoomPublisher(const room::MqttSettings& settings)
    : topic_(room::control_topic(settings.prefix, settings.exhibit)),
      origin_(settings.name),
      session_(room::random_session()),
      pace_(control::RateLimiter::one_per(kMinRoomPublishInterval, control::monotonic_ns())),
      link_(link_settings(settings)) {
  spdlog::info("inputd: publishing the controls of exhibit '{}' to {} as origin '{}'",
               settings.exhibit, topic_, origin_);
}

void RoomPublisher::service(const std::vector<pollfd>& fds) {
  (void)link_.service(fds);  // subscribed to nothing: nothing arrives
  publish_if_due(control::monotonic_ns());
}

int RoomPublisher::poll_timeout_ms() const {
  const int link_ms = link_.poll_timeout_ms();
  if (!waiting_) return link_ms;
  // Rounded up, so we do not wake a little early and spin.
  const auto turn_ms =
      static_cast<int>((pace_.wait_ns(control::monotonic_ns()) + 999'999) / 1'000'000);
  return link_ms < 0 ? turn_ms : std::min(link_ms, turn_ms);
}

void RoomPublisher::publish_state(const control::Update& state, std::uint64_t t_ns) {
  if (state.empty()) return;
  if (!waiting_ && published_ && state == last_state_) return;
  // A waiting state's inputs are older than this one's: the merged state keeps the oldest time.
  waiting_ = Waiting{state, waiting_ ? std::min(waiting_->t_ns, t_ns) : t_ns};
  publish_if_due(control::monotonic_ns());
}

void RoomPublisher::publish_if_due(std::uint64_t now_ns) {
  if (!waiting_) return;
  if (published_ && waiting_->state == last_state_) {  // changed and changed back meanwhile
    waiting_.reset();
    return;
  }
  if (!pace_.allow(now_ns)) return;
  Waiting waiting = std::move(*waiting_);
  waiting_.reset();
  room::ControlMessage message;
  message.origin = origin_;
  message.session = session_;
  message.request.seq = next_seq_++;
  message.request.t_ns = waiting.t_ns;
  message.request.command = control::Command::Set;
  message.request.assignments = waiting.state;
  link_.publish_retained(topic_, room::encode_control_payload(message));
  last_state_ = std::move(waiting.state);
  published_ = true;
}

}  // namespace hatchlight::inputd
