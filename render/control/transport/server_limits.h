#pragma once
// The control server's caps, each with what happens past it. Together they bound the memory
// any number of clients can make the renderer hold: at most kMaxClients connections, each with
// at most kMaxClientOutputBytes of unsent reply lines (all of them together at most
// kMaxTotalOutputBytes), plus at most kMaxScreenshotsInFlight PNG payloads (one frame each).
#include <chrono>
#include <cstddef>

namespace hatchlight::control {

// Connections served at once: a kiosk has one daemon and the odd `ctl`, so 32 is ample. Past
// it a newcomer is refused `error 0 clients too many clients (32)`, unless it is privileged
// (root or the server's own uid): then the longest-idle unprivileged client makes room.
inline constexpr std::size_t kMaxClients = 32;

// Unsent reply lines one client may leave queued (a screenshot's payload is not counted here:
// kMaxScreenshotsInFlight bounds those). 8 MiB is about 15 000 status replies, far beyond what
// a reading client ever leaves; past it the client is told `error <seq> clients output backlog …`
// (best effort) and dropped.
inline constexpr std::size_t kMaxClientOutputBytes = 8u << 20;

// Unsent reply lines of all clients together: 32 MiB, so 32 non-readers cannot make the
// renderer hold 32 × kMaxClientOutputBytes. Past it the client with the largest backlog is
// told `error 0 clients output backlog …` (best effort) and dropped.
inline constexpr std::size_t kMaxTotalOutputBytes = 32u << 20;

// Screenshots from request until the payload's last byte is written: one per connection (a
// second gets `error <seq> screenshot … seq N is in flight`) and this many across all
// connections (past it `error <seq> screenshot busy: …`). Each holds one encoded frame, up to
// kMaxPngBytes, so 4 of them stay far below the renderer's own frame memory at most sizes.
inline constexpr std::size_t kMaxScreenshotsInFlight = 4;

// A connection without a complete request line for this long is told
// `error 0 idle no request for N s` and closed, so silent connections cannot hold the slots.
// hatchlight.toml's `[control] idle_timeout_s` sets it; the input daemon sends its devices
// report every 10 s when it has nothing else to send, so it never idles out.
inline constexpr std::chrono::seconds kDefaultIdleTimeout{30};

// A client with replies waiting that takes no byte of them for this long is dropped (told
// `error 0 clients took no reply for 5 s`, best effort): a client that reads drains its socket
// in milliseconds, while one that stopped reading would otherwise keep its screenshot slot, and
// with it one of the kMaxScreenshotsInFlight, until a backlog cap caught it (tens of seconds).
inline constexpr std::chrono::seconds kMaxWriteStall{5};

// A refused or dropped connection is not closed at once: its write side is shut after the
// error line and its input drained for at most this long, so the peer reads the line (a close
// with its request unread would reset the connection and lose the line). Past it: closed.
inline constexpr std::chrono::milliseconds kLingerTime{1000};
// Refused connections draining at once; past it the oldest is closed at once, so a connect
// flood costs a bounded number of descriptors.
inline constexpr std::size_t kMaxLingeringConnections = 64;

}  // namespace hatchlight::control
