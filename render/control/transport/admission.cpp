#include "control/transport/admission.h"

#include <algorithm>
#include <string>

namespace hatchlight::control {

SlotDecision decide_slot(std::span<const ConnectionSlot> slots, std::size_t max_clients,
                         bool newcomer_privileged) {
  if (slots.size() < max_clients) return {true, std::nullopt};
  if (!newcomer_privileged) return {false, std::nullopt};
  const ConnectionSlot* longest_idle = nullptr;
  for (const ConnectionSlot& slot : slots) {
    if (slot.privileged) continue;
    if (!longest_idle || slot.last_request_ns < longest_idle->last_request_ns) longest_idle = &slot;
  }
  if (!longest_idle) return {false, std::nullopt};
  return {true, longest_idle->id};
}

std::vector<ClientId> idle_clients(std::span<const ConnectionSlot> slots, std::uint64_t now_ns,
                                   std::uint64_t idle_timeout_ns) {
  std::vector<ClientId> idle;
  for (const ConnectionSlot& slot : slots) {
    if (now_ns >= slot.last_request_ns && now_ns - slot.last_request_ns >= idle_timeout_ns) {
      idle.push_back(slot.id);
    }
  }
  return idle;
}

std::optional<std::uint64_t> ns_until_next_idle(std::span<const ConnectionSlot> slots,
                                                std::uint64_t now_ns,
                                                std::uint64_t idle_timeout_ns) {
  std::optional<std::uint64_t> soonest;
  for (const ConnectionSlot& slot : slots) {
    const std::uint64_t deadline = slot.last_request_ns + idle_timeout_ns;
    const std::uint64_t left = deadline > now_ns ? deadline - now_ns : 0;
    if (!soonest || left < *soonest) soonest = left;
  }
  return soonest;
}

std::optional<Error> screenshot_refusal(std::optional<std::uint64_t> own_in_flight_seq,
                                        std::size_t in_flight_total, std::size_t max_in_flight) {
  if (own_in_flight_seq) {
    return Error{"screenshot", "one at a time per connection: seq " +
                                   std::to_string(*own_in_flight_seq) + " is in flight"};
  }
  if (in_flight_total >= max_in_flight) {
    return Error{"screenshot", "busy: " + std::to_string(in_flight_total) +
                                   " screenshots in flight; try again after the next frame"};
  }
  return std::nullopt;
}

}  // namespace hatchlight::control
