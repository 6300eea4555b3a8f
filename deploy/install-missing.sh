#!/bin/bash
# Installs those of the given Debian packages that are missing (apt-get, as root or through
# sudo), saying which on stderr under the caller's name: deploy/bootstrap.sh,
# deploy/cross-test-aarch64.sh, deploy/bench-peers.sh and deploy/format.sh share it.
# usage: deploy/install-missing.sh CALLER PACKAGE...
set -euo pipefail
caller=$1
shift
missing=()
for package in "$@"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$package")
done
if (( ${#missing[@]} == 0 )); then
  echo "$caller: all $# packages present" >&2
  exit 0
fi
echo "$caller: installing ${missing[*]}" >&2
as_root=()
(( EUID == 0 )) || as_root=(sudo)
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends \
  "${missing[@]}"
