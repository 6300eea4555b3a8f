#pragma once
// Who may talk to the control socket. Pure, so the decision is testable without other users.
#include <optional>
#include <span>
#include <sys/types.h>

namespace hatchlight::control {

struct PeerIdentity {
  uid_t uid;
  gid_t gid;                      // primary group
  std::span<const gid_t> groups;  // supplementary groups (may be empty)
};

// Root or the server's own uid: always allowed, and always given a connection slot.
bool peer_privileged(uid_t uid, uid_t server_uid);

// A privileged peer, or (when allowed_gid is set) a member of that group.
bool peer_allowed(const PeerIdentity& peer, uid_t server_uid, std::optional<gid_t> allowed_gid);

}  // namespace hatchlight::control
