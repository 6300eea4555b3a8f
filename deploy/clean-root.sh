# shellcheck shell=bash
# A clean Debian 12 (bookworm) root for tests that install the packages: debootstrap once,
# cached as a tarball, unpacked fresh for every run; chroot mounts and their cleanup.
# Sourced by bash scripts (set -euo pipefail), not run:
#
#   source "$root/deploy/clean-root.sh"
#   clean_root_prepare "$work"     # mirror check, debootstrap (once), unpack → $clean_root
#   clean_root_chroot              # /proc, a minimal /dev, the apt cache, policy-rc.d, resolv.conf
#   clean_root_run apt-get ...     # a command in the chroot with a clean environment
#
# clean_root_prepare sets an EXIT trap (clean_root_cleanup: unmount everything it mounted,
# then delete the root); a caller with its own EXIT trap calls clean_root_cleanup from it.
# In $work it keeps bookworm-root.tar (the cached root), apt-archives/ (the .debs apt
# downloads, bind-mounted at the root's /var/cache/apt/archives) and debootstrap.log.
# A caller that boots the root instead of chrooting (systemd-nspawn) skips clean_root_chroot
# and uses $clean_root and $clean_root_archives itself.
#
# Anything that makes the root impossible here (not root, no mirror, no debootstrap) calls
# clean_root_skip MESSAGE, which prints and exits 77 unless the caller defines its own.
# HATCHLIGHT_DEBIAN_MIRROR=URL overrides the mirror (default: the one this machine's apt uses,
# else deb.debian.org).

clean_root=""
clean_root_archives=""
clean_root_mirror=""
clean_root_mounts=()

if ! declare -F clean_root_skip >/dev/null; then
  clean_root_skip() { echo "clean-root: SKIPPED: $*"; exit 77; }
fi

# The Debian mirror apt uses here (deb822 URIs: or one-line deb), else deb.debian.org.
clean_root_find_mirror() {
  local found
  found=$(grep -hoE '^(URIs:[[:space:]]*|deb[[:space:]]+)(\[[^]]*\][[:space:]]*)?https?://[^[:space:]]+/debian/?([[:space:]]|$)' \
            /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources \
            2>/dev/null | grep -oE 'https?://[^[:space:]]+' | head -n1 || true)
  found=${HATCHLIGHT_DEBIAN_MIRROR:-${found:-http://deb.debian.org/debian}}
  echo "${found%/}"
}

clean_root_cleanup() {
  local i
  for (( i=${#clean_root_mounts[@]}-1; i>=0; i-- )); do
    umount "${clean_root_mounts[i]}" 2>/dev/null || umount -l "${clean_root_mounts[i]}" 2>/dev/null || true
  done
  clean_root_mounts=()
  # Remove the root only once nothing is mounted in it (never delete through a bind mount).
  if [[ -n $clean_root && -d $clean_root ]] && ! grep -q " $clean_root/" /proc/self/mounts; then
    rm -rf "$clean_root"
  fi
}

# clean_root_prepare WORK: a fresh root at WORK/root ($clean_root), from the cached tarball.
clean_root_prepare() {
  local work=$1 tarball stale
  (( EUID == 0 )) || clean_root_skip "needs root (debootstrap, chroot, mount)"
  clean_root_mirror=$(clean_root_find_mirror)
  curl -fsS --max-time 20 -o /dev/null "$clean_root_mirror/dists/bookworm/Release" \
    || clean_root_skip "the Debian mirror $clean_root_mirror can't be reached"
  if ! command -v debootstrap >/dev/null; then
    echo "clean-root: installing debootstrap"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap \
      || clean_root_skip "debootstrap is missing and can't be installed"
  fi

  tarball="$work/bookworm-root.tar"
  clean_root="$work/root"
  clean_root_archives="$work/apt-archives"
  mkdir -p "$work" "$clean_root_archives"
  trap clean_root_cleanup EXIT
  # A root left behind by a killed run: unmount what is still mounted there, then start over.
  while read -r stale; do
    umount -l "$stale" || true
  done < <(grep -o " $clean_root/[^ ]*" /proc/self/mounts | sort -r)
  rm -rf "$clean_root"

  if [[ ! -f $tarball ]]; then
    echo "clean-root: debootstrap bookworm from $clean_root_mirror (once; cached as $tarball)"
    if ! debootstrap --variant=minbase bookworm "$clean_root.new" "$clean_root_mirror" \
           >"$work/debootstrap.log" 2>&1; then
      tail -n 20 "$work/debootstrap.log"
      rm -rf "$clean_root.new"
      if grep -qiE 'failed to download|unable to (fetch|connect)|could not resolve|connection (refused|timed out)' \
           "$work/debootstrap.log"; then
        clean_root_skip "debootstrap can't download from $clean_root_mirror"
      fi
      echo "clean-root: FAILED: debootstrap (log: $work/debootstrap.log)" >&2
      return 1
    fi
    chroot "$clean_root.new" apt-get update -qq
    chroot "$clean_root.new" apt-get clean
    tar -C "$clean_root.new" -cf "$tarball.tmp" . && mv "$tarball.tmp" "$tarball"
    rm -rf "$clean_root.new"
  fi
  mkdir -p "$clean_root"
  tar -C "$clean_root" -xf "$tarball"
}

# clean_root_chroot: what a chroot needs — /proc, a minimal /dev (with /dev/fd), the cached apt archives,
# name resolution — and a policy-rc.d that refuses to start services (as in Debian's build
# chroots; systemd is not running there anyway).
clean_root_chroot() {
  local node name major minor
  mount -t proc proc "$clean_root/proc"; clean_root_mounts+=("$clean_root/proc")
  mount -t tmpfs -o mode=0755,nosuid dev "$clean_root/dev"; clean_root_mounts+=("$clean_root/dev")
  for node in null:1:3 zero:1:5 full:1:7 random:1:8 urandom:1:9 tty:5:0; do
    IFS=: read -r name major minor <<<"$node"
    mknod -m 666 "$clean_root/dev/$name" c "$major" "$minor"
  done
  mkdir -p "$clean_root/dev/shm" "$clean_root/dev/pts"
  # bash's process substitution and /dev/stdin-style paths.
  ln -s /proc/self/fd "$clean_root/dev/fd"
  for node in stdin:0 stdout:1 stderr:2; do
    ln -s "/proc/self/fd/${node#*:}" "$clean_root/dev/${node%%:*}"
  done
  mount --bind "$clean_root_archives" "$clean_root/var/cache/apt/archives"
  clean_root_mounts+=("$clean_root/var/cache/apt/archives")
  cp /etc/resolv.conf "$clean_root/etc/resolv.conf" 2>/dev/null || true
  printf '#!/bin/sh\nexit 101\n' >"$clean_root/usr/sbin/policy-rc.d"
  chmod +x "$clean_root/usr/sbin/policy-rc.d"
}

# clean_root_run CMD...: CMD in the chroot, with only PATH and DEBIAN_FRONTEND set.
clean_root_run() {
  chroot "$clean_root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin \
    DEBIAN_FRONTEND=noninteractive "$@"
}
