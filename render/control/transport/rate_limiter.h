#pragma once
// Token bucket: `rate` messages per second sustained, bursts of up to `burst`. Pure: the
// caller passes monotonic time, so tests need no sleeping. The server refuses what it does not
// allow; the daemon paces itself with one (burst 1) and sleeps for wait_ns().
#include <chrono>
#include <cstdint>

namespace hatchlight::control {

class RateLimiter {
 public:
  RateLimiter(double rate_per_second, double burst, std::uint64_t now_ns);
  // At most one message per `interval`, no burst: a sender pacing itself.
  static RateLimiter one_per(std::chrono::nanoseconds interval, std::uint64_t now_ns);
  // Takes one token if available; false means the message should be refused.
  bool allow(std::uint64_t now_ns);
  // Nanoseconds from `now_ns` until allow() would take a token; 0 when it would now.
  std::uint64_t wait_ns(std::uint64_t now_ns) const;

 private:
  double rate_per_ns_;
  double burst_;
  double tokens_;
  std::uint64_t last_ns_;

  double tokens_at(std::uint64_t now_ns) const;
};

}  // namespace hatchlight::control
