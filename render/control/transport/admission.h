#pragma once
// Who gets a slot: a connection slot (privileged peers always, idle connections time out) and
// a screenshot slot. Pure: the server passes what it knows of its clients and the time, so the
// rules are testable without sockets or other users. The caps are in server_limits.h.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "control/util/result.h"

namespace hatchlight::control {

using ClientId = std::uint64_t;  // never reused within one server's life

struct ConnectionSlot {
  ClientId id = 0;
  bool privileged = false;            // root or the server's own uid (peer_privileged)
  std::uint64_t last_request_ns = 0;  // its last complete request line, else when it connected
};

// What to do with a newcomer when `slots` are taken.
struct SlotDecision {
  bool admit = false;
  std::optional<ClientId> drop;  // set: admit only after dropping this client to make room
};
// Below `max_clients`: admit. Full: a privileged newcomer takes the slot of the longest-idle
// unprivileged client; anyone else, or a privileged one when every client is privileged, is
// refused.
SlotDecision decide_slot(std::span<const ConnectionSlot> slots, std::size_t max_clients,
                         bool newcomer_privileged);

// The clients with no complete request for `idle_timeout_ns` at `now_ns`, to be closed.
std::vector<ClientId> idle_clients(std::span<const ConnectionSlot> slots, std::uint64_t now_ns,
                                   std::uint64_t idle_timeout_ns);
// Nanoseconds until the next client reaches its idle timeout (0: one has); none: no clients.
std::optional<std::uint64_t> ns_until_next_idle(std::span<const ConnectionSlot> slots,
                                                std::uint64_t now_ns,
                                                std::uint64_t idle_timeout_ns);

// A screenshot request is refused (field "screenshot") while this connection has one in flight
// (`own_in_flight_seq`, named in the message) or `in_flight_total` reached `max_in_flight`.
std::optional<Error> screenshot_refusal(std::optional<std::uint64_t> own_in_flight_seq,
                                        std::size_t in_flight_total, std::size_t max_in_flight);

}  // namespace hatchlight::control
