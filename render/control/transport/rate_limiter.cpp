#include "control/transport/rate_limiter.h"

#include <algorithm>

namespace hatchlight::control {

RateLimiter::RateLimiter(double rate_per_second, double burst, std::uint64_t now_ns)
    : rate_per_ns_(rate_per_second / 1e9), burst_(burst), tokens_(burst), last_ns_(now_ns) {}

bool RateLimiter::allow(std::uint64_t now_ns) {
  if (now_ns > last_ns_) {
    tokens_ = std::min(burst_, tokens_ + static_cast<double>(now_ns - last_ns_) * rate_per_ns_);
    last_ns_ = now_ns;
  }
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

}  // namespace hatchlight::control
