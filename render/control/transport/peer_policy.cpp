#include "control/transport/peer_policy.h"

#include <algorithm>

namespace hatchlight::control {

bool peer_allowed(const PeerIdentity& peer, uid_t server_uid, std::optional<gid_t> allowed_gid) {
  if (peer.uid == 0 || peer.uid == server_uid) return true;
  if (!allowed_gid) return false;
  return peer.gid == *allowed_gid ||
         std::find(peer.groups.begin(), peer.groups.end(), *allowed_gid) != peer.groups.end();
}

}  // namespace hatchlight::control
