#include "kiosk/room_member.h"

#include <spdlog/spdlog.h>

#include "control/util/monotonic_clock.h"
#include "control/room/room_payload.h"
#include "control/room/room_topics.h"

namespace hatchlight::app {

namespace {

namespace room = control::room;

constexpr std::chrono::milliseconds kLeaveTimeout{500};

std::string join_keys(const control::Update& update) {
  std::string keys;
  for (const control::Assignment& assignment : update)
    keys += (keys.empty() ? "" : ",") + assignment.key;
  return keys;
}

std::string join(const std::vector<std::string>& keys) {
  std::string joined;
  for (const std::string& key : keys) joined += (joined.empty() ? "" : ",") + key;
  return joined;
}

}  // namespace

RoomMember::RoomMember(const room::MqttSettings& settings)
    : control_topic_(room::control_topic(settings.prefix, settings.exhibit)),
      status_topic_(room::status_topic(settings.prefix, settings.exhibit, settings.name)),
      status_interval_ns_(static_cast<std::uint64_t>(settings.status_interval_s * 1e9)),
      link_(link_settings(settings)) {
  spdlog::info("mqtt: kiosk '{}' of exhibit '{}': following {}, status on {}", settings.name,
               settings.exhibit, control_topic_, status_topic_);
}

room::LinkSettings RoomMember::link_settings(const room::MqttSettings& settings) const {
  room::LinkSettings link = room::link_settings_for(
      settings, "hatchlight-kiosk-" + settings.exhibit + "-" + settings.name);
  link.will = room::LinkSettings::Will{status_topic_, room::encode_status_payload({false, {}})};
  link.subscriptions = {control_topic_};  // control only: a kiosk never publishes it
  link.max_payload_bytes = room::kMaxControlPayloadBytes;
  return link;
}

int RoomMember::poll_timeout_ms(std::uint64_t now_ns) const {
  const int link_ms = link_.poll_timeout_ms();
  const int status_ms = next_status_ns_ > now_ns
                            ? static_cast<int>((next_status_ns_ - now_ns + 999'999) / 1'000'000)
                            : 0;
  return link_ms < 0 ? status_ms : std::min(link_ms, status_ms);
}

std::vector<control::Request> RoomMember::service(const std::vector<pollfd>& fds) {
  std::vector<control::Request> updates;
  for (room::InboundMessage& message : link_.service(fds)) {
    if (message.topic != control_topic_)
      continue;  // not subscribed; ignore what a broker sends anyway
    control::Result<room::ControlMessage> parsed =
        message.payload_bytes > room::kMaxControlPayloadBytes
            ? control::Result<room::ControlMessage>(control::Error{
                  "payload", std::to_string(message.payload_bytes) + " bytes, more than " +
                                 std::to_string(room::kMaxControlPayloadBytes)})
            : room::parse_control_payload(message.payload);
    if (!parsed) {
      ++rejected_;
      spdlog::error("mqtt: {}: rejected: {}: {}; state unchanged", message.topic,
                    parsed.error().field, parsed.error().message);
      continue;
    }
    room::ControlMessage& control = parsed.value();
    const room::UpdateStamp stamp{control.origin, control.session, control.request.seq};
    room::OrderDecision decision =
        order_.accept(stamp, message.retained, control.request.assignments);
    switch (decision.verdict) {
      case room::Verdict::Stale:
        spdlog::debug("mqtt: {}: seq {} from {} already applied; dropped", message.topic, stamp.seq,
                      stamp.origin);
        break;
      case room::Verdict::KeptLocal:
        spdlog::info("mqtt: retained seq {} from {}: kept the local {} (changed here since)",
                     stamp.seq, stamp.origin, join(decision.kept_local));
        break;
      case room::Verdict::Apply:
        if (!decision.kept_local.empty()) {
          spdlog::info("mqtt: retained seq {} from {}: kept the local {} (changed here since)",
                       stamp.seq, stamp.origin, join(decision.kept_local));
        }
        // The room test measures the spread between kiosks from these lines (SPDLOG_LEVEL=debug).
        spdlog::debug("mqtt: applied origin={} seq={} retained={} keys={} at_ns={}", stamp.origin,
                      stamp.seq, message.retained ? 1 : 0, join_keys(decision.to_apply),
                      control::monotonic_ns());
        control.request.assignments = std::move(decision.to_apply);
        updates.push_back(std::move(control.request));
        break;
    }
  }
  return updates;
}

void RoomMember::publish_status(std::vector<control::ReplyField> fields, std::uint64_t now_ns) {
  fields.push_back({"rejected", std::to_string(rejected_)});
  link_.publish_retained(status_topic_, room::encode_status_payload({true, std::move(fields)}));
  next_status_ns_ = now_ns + status_interval_ns_;
}

void RoomMember::leave() {
  link_.close(status_topic_, room::encode_status_payload({false, {}}), kLeaveTimeout);
}

}  // namespace hatchlight::app
