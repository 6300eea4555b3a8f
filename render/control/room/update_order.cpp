#include "control/room/update_order.h"

#include <algorithm>

namespace hatchlight::control::room {

void UpdateOrder::local_change(const std::vector<std::string_view>& keys) {
  for (std::string_view key : keys) {
    if (std::find(local_keys_.begin(), local_keys_.end(), key) == local_keys_.end()) {
      local_keys_.emplace_back(key);
    }
  }
}

OrderDecision UpdateOrder::accept(const UpdateStamp& stamp, bool retained, const Update& update) {
  OrderDecision decision;
  auto mark = std::find_if(origins_.begin(), origins_.end(),
                           [&](const OriginMark& m) { return m.origin == stamp.origin; });
  if (mark != origins_.end() && mark->session == stamp.session && stamp.seq <= mark->seq) {
    decision.verdict = Verdict::Stale;
    mark->heard = ++heard_counter_;
    return decision;
  }
  for (const Assignment& assignment : update) {
    const bool local =
        std::find(local_keys_.begin(), local_keys_.end(), assignment.key) != local_keys_.end();
    if (retained && local) {
      decision.kept_local.push_back(assignment.key);
    } else {
      decision.to_apply.push_back(assignment);
    }
  }
  for (const Assignment& applied : decision.to_apply) std::erase(local_keys_, applied.key);
  decision.verdict =
      decision.to_apply.empty() && !update.empty() ? Verdict::KeptLocal : Verdict::Apply;
  remember(stamp);
  return decision;
}

void UpdateOrder::remember(const UpdateStamp& stamp) {
  auto mark = std::find_if(origins_.begin(), origins_.end(),
                           [&](const OriginMark& m) { return m.origin == stamp.origin; });
  if (mark == origins_.end()) {
    if (origins_.size() >= kMaxOrigins) {
      origins_.erase(std::min_element(
          origins_.begin(), origins_.end(),
          [](const OriginMark& a, const OriginMark& b) { return a.heard < b.heard; }));
    }
    origins_.push_back({stamp.origin});
    mark = origins_.end() - 1;
  }
  mark->session = stamp.session;
  mark->seq = stamp.seq;
  mark->heard = ++heard_counter_;
}

}  // namespace hatchlight::control::room
