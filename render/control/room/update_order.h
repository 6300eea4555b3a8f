#pragma once
// Which network control updates a kiosk applies. The rule (deploy/README.md, "Ordering"):
//
//  1. Each update carries (origin, session, seq). seq grows within a session; a sender that
//     restarts picks a new random session. An update whose origin and session the kiosk has
//     seen with a seq >= this one is stale — a QoS 1 duplicate, or the retained copy the broker
//     hands out again on every reconnect — and is dropped whole.
//  2. A *live* update (the broker forwards it as it is published) is news: it is applied.
//  3. A *retained* update (the broker's stored copy, delivered because we just subscribed) was
//     published at some time before this connection. Keys that a local input (the kiosk's own
//     control socket, t_ns != 0) changed since the network last set them are kept as they are:
//     without synchronised clocks the kiosk cannot tell whether the stored update is older than
//     the local change, and the person at the kiosk wins. The other keys are applied. The
//     kiosk follows the room again with the next live update.
//
// So an old retained message never overrides a newer local change, duplicates never re-apply,
// and a restarted sender is followed at once. Memory is bounded: at most kMaxOrigins senders
// are remembered (least recently heard forgotten first; a forgotten sender's next update counts
// as new) and at most one entry per vocabulary key for local changes.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "control/assignment.h"

namespace hatchlight::control::room {

struct UpdateStamp {
  std::string origin;
  std::uint64_t session = 0;
  std::uint64_t seq = 0;
};

enum class Verdict {
  Apply,      // apply `to_apply` (all of it, or all but the locally changed keys)
  Stale,      // already applied this or a later update of the same session: drop it
  KeptLocal,  // retained, and every key it sets was changed locally since: nothing to apply
};

struct OrderDecision {
  Verdict verdict = Verdict::Apply;
  Update to_apply;
  std::vector<std::string> kept_local;  // keys left at their local values
};

class UpdateOrder {
 public:
  static constexpr std::size_t kMaxOrigins = 16;

  // A local input changed these keys.
  void local_change(const std::vector<std::string_view>& keys);
  // Decides and remembers: after Apply or KeptLocal the stamp counts as seen and the applied
  // keys are no longer "changed locally".
  OrderDecision accept(const UpdateStamp& stamp, bool retained, const Update& update);

  std::size_t origins_remembered() const { return origins_.size(); }
  std::size_t local_keys() const { return local_keys_.size(); }

 private:
  struct OriginMark {
    std::string origin;
    std::uint64_t session = 0;
    std::uint64_t seq = 0;
    std::uint64_t heard = 0;  // use counter, for forgetting the least recently heard
  };
  void remember(const UpdateStamp& stamp);

  std::vector<OriginMark> origins_;
  std::vector<std::string> local_keys_;
  std::uint64_t heard_counter_ = 0;
};

}  // namespace hatchlight::control::room
