#pragma once
// Token bucket: `rate` messages per second sustained, bursts of up to `burst`. Pure: the
// caller passes monotonic time, so tests need no sleeping.
#include <cstdint>

namespace hatchlight::control {

class RateLimiter {
 public:
  RateLimiter(double rate_per_second, double burst, std::uint64_t now_ns);
  // Takes one token if available; false means the message should be refused.
  bool allow(std::uint64_t now_ns);

 private:
  double rate_per_ns_;
  double burst_;
  double tokens_;
  std::uint64_t last_ns_;
};

}  // namespace hatchlight::control
