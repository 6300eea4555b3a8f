#include "control/transport/peer_policy.h"

#include <algorithm>

namespace hatchlight::control {

bool peer_privileged(uid_t uid, uid_t server_uid) { return uid == 0 || uid == server_uid; }

bool peer_allowed(const PeerIdentity& peer, uid_t server_uid, std::optional<gid_t> allowed_gid) {
  if (peer_privileged(peer.uid, server_uid)) return true;
  if (!allowed_gid) return false;
  return peer.gid == *allowed_gid ||
         std::find(peer.groups.begin(), peer.groups.end(), *allowed_gid) != peer.groups.end();
}

}  // namespace hatchlight::control
