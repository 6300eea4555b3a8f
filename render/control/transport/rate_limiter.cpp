#include "control/transport/rate_limiter.h"

#include <algorithm>
#include <cmath>

namespace hatchlight::control {

RateLimiter::RateLimiter(double rate_per_second, double burst, std::uint64_t now_ns)
    : rate_per_ns_(rate_per_second / 1e9), burst_(burst), tokens_(burst), last_ns_(now_ns) {}

RateLimiter RateLimiter::one_per(std::chrono::nanoseconds interval, std::uint64_t now_ns) {
  return RateLimiter(1e9 / static_cast<double>(std::max<std::int64_t>(interval.count(), 1)), 1.0,
                     now_ns);
}

double RateLimiter::tokens_at(std::uint64_t now_ns) const {
  if (now_ns <= last_ns_) return tokens_;
  return std::min(burst_, tokens_ + static_cast<double>(now_ns - last_ns_) * rate_per_ns_);
}

bool RateLimiter::allow(std::uint64_t now_ns) {
  tokens_ = tokens_at(now_ns);
  last_ns_ = std::max(last_ns_, now_ns);
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

std::uint64_t RateLimiter::wait_ns(std::uint64_t now_ns) const {
  const double missing = 1.0 - tokens_at(now_ns);
  if (missing <= 0.0) return 0;
  return static_cast<std::uint64_t>(std::ceil(missing / rate_per_ns_));
}

}  // namespace hatchlight::control
