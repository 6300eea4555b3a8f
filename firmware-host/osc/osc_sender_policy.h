#pragma once
// Who may send show control, and how fast: a datagram is admitted only from an address on the
// allow-list ([osc] allow), and then only within that sender's token bucket. Checked before a
// datagram is decoded, so a stranger or a flood costs one lookup. Pure: the caller passes the
// sender's address and monotonic time.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "control/transport/rate_limiter.h"

namespace hatchlight::osc {

// Per sender address: a fader or an XY pad streams at its surface's frame rate (TouchOSC and
// QLab send up to ~100 messages/s while moving), so 200/s sustained with bursts of 50 never
// holds back a person; past it datagrams are dropped (the renderer draws at most 60 frames/s,
// and the daemon coalesces per key anyway), so a runaway script cannot busy the daemon.
inline constexpr double kOscMessagesPerSecond = 200.0;
inline constexpr double kOscBurstMessages = 50.0;

// Strangers whose first datagram was logged; past this many, further strangers are not logged
// one by one (the set would otherwise grow with every spoofed source address).
inline constexpr std::size_t kMaxLoggedStrangers = 64;

class OscSenderPolicy {
 public:
  enum class Verdict {
    Admit,
    NotAllowed,  // not on the allow-list
    OverRate,    // allowed, but over its rate: dropped
  };
  struct Decision {
    Verdict verdict;
    // The first refusal of a run of them (for this sender, and this reason): log it. Later
    // ones are dropped silently until the sender is admitted again, so a flood of refused
    // datagrams writes one log line, not one per datagram.
    bool first_of_run;
  };

  // `allowed`: numeric IPv4/IPv6 addresses (as inet_ntop writes them).
  explicit OscSenderPolicy(std::vector<std::string> allowed);

  Decision admit(const std::string& address, std::uint64_t now_ns);

 private:
  struct Sender {
    control::RateLimiter bucket;
    bool refusing = false;  // in a run of OverRate refusals
  };
  std::map<std::string, Sender> senders_;  // one per allowed address, made when first seen
  std::vector<std::string> allowed_;
  // Strangers already logged, at most kMaxLoggedStrangers.
  std::vector<std::string> logged_strangers_;
};

}  // namespace hatchlight::osc
