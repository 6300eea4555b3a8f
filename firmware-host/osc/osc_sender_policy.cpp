#include "osc/osc_sender_policy.h"

#include <algorithm>

namespace hatchlight::osc {

OscSenderPolicy::OscSenderPolicy(std::vector<std::string> allowed) : allowed_(std::move(allowed)) {}

OscSenderPolicy::Decision OscSenderPolicy::admit(const std::string& address, std::uint64_t now_ns) {
  if (std::find(allowed_.begin(), allowed_.end(), address) == allowed_.end()) {
    const bool known = std::find(logged_strangers_.begin(), logged_strangers_.end(), address) !=
                       logged_strangers_.end();
    const bool log = !known && logged_strangers_.size() < kMaxLoggedStrangers;
    if (log) logged_strangers_.push_back(address);
    return {Verdict::NotAllowed, log};
  }
  auto [entry, added] = senders_.try_emplace(
      address, Sender{control::RateLimiter(kOscMessagesPerSecond, kOscBurstMessages, now_ns)});
  Sender& sender = entry->second;
  if (!sender.bucket.allow(now_ns)) {
    const bool first = !sender.refusing;
    sender.refusing = true;
    return {Verdict::OverRate, first};
  }
  sender.refusing = false;
  return {Verdict::Admit, false};
}

}  // namespace hatchlight::osc
