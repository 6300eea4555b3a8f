#!/bin/bash
# Installs the built .deb packages into a clean Debian 12 root (debootstrap, chroot) and runs
# the installed renderer there: what a technician's `apt install ./hatchlight-*.deb` does on
# a fresh kiosk, minus the display.
#
# usage: deploy/install-test.sh [BUILD_DIR]        (as root; BUILD_DIR defaults to build/)
#
# 1. `cpack -G DEB` in BUILD_DIR makes hatchlight-renderer_*.deb and hatchlight-inputd_*.deb.
# 2. A minimal bookworm root (deploy/clean-root.sh) is made once with debootstrap from the
#    mirror this machine's apt uses and cached as BUILD_DIR/install-test/bookworm-root.tar
#    (reruns unpack it); the .debs' dependencies that apt downloads are cached in
#    BUILD_DIR/install-test/apt-archives.
# 3. In a chroot (with /proc and a minimal /dev, always unmounted on exit): apt-get install
#    ./hatchlight-*.deb, then the checks: user and group `hatchlight`, /etc/hatchlight/*.toml,
#    and `hatchlight render --scene default` (surfaceless llvmpipe) writes a PNG.
#
# HATCHLIGHT_DEBIAN_MIRROR=URL overrides the mirror.
# Exit status: 0 passed, 1 failed, 77 skipped (not root, or the mirror can't be reached).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
work="$build/install-test"
started=$(date +%s)

say() { echo "install-test: $*"; }
clean_root_skip() { say "SKIPPED: $*"; exit 77; }
# shellcheck source=deploy/clean-root.sh
source "$root/deploy/clean-root.sh"

# --- the packages -----------------------------------------------------------------------
say "building the .deb packages (cpack) in $build"
# Only the two packaged executables: cpack's install step must not build every test first.
cmake -DCMAKE_SKIP_INSTALL_ALL_DEPENDENCY=ON "$build" >/dev/null
cmake --build "$build" --target hatchlight hatchlight-inputd -j"${JOBS:-2}" >/dev/null
rm -f "$build"/hatchlight-*.deb
(cd "$build" && cpack -G DEB >/dev/null)
debs=("$build"/hatchlight-renderer_*.deb "$build"/hatchlight-inputd_*.deb)
for deb in "${debs[@]}"; do [[ -f $deb ]] || { say "FAILED: cpack made no $deb"; exit 1; }; done

# --- the clean root (cached) and the chroot ----------------------------------------------
clean_root_prepare "$work"
clean_root_chroot
chroot_dir=$clean_root
mkdir -p "$chroot_dir/tmp/debs"
cp "${debs[@]}" "$chroot_dir/tmp/debs/"

in_root() { clean_root_run "$@"; }
inside_debs=()
for deb in "${debs[@]}"; do inside_debs+=("/tmp/debs/${deb##*/}"); done
install_debs() { in_root apt-get install -y -qq --no-install-recommends "${inside_debs[@]}"; }
say "apt-get install ${debs[*]##*/}"
if ! install_debs >"$work/apt.log" 2>&1; then
  # The cached package lists may be older than the mirror: refresh once and retry.
  in_root apt-get update -qq >>"$work/apt.log" 2>&1
  install_debs >>"$work/apt.log" 2>&1 || { tail -n 30 "$work/apt.log"; say "FAILED: apt-get install"; exit 1; }
fi

# --- the checks --------------------------------------------------------------------------
failures=0
check() {
  local what=$1; shift
  if "$@" >/dev/null 2>&1; then say "ok: $what"; else say "FAILED: $what"; failures=$((failures + 1)); fi
}
check "user hatchlight exists" in_root getent passwd hatchlight
check "group hatchlight exists" in_root getent group hatchlight
check "user hatchlight's primary group is hatchlight" \
  test "$(in_root id -gn hatchlight)" = hatchlight
check "/etc/hatchlight/hatchlight.toml installed" test -f "$chroot_dir/etc/hatchlight/hatchlight.toml"
check "/etc/hatchlight/inputd.toml installed" test -f "$chroot_dir/etc/hatchlight/inputd.toml"
check "the .toml files are conffiles" \
  grep -qx /etc/hatchlight/hatchlight.toml "$chroot_dir/var/lib/dpkg/info/hatchlight-renderer.conffiles"
check "units installed" test -f "$chroot_dir/lib/systemd/system/hatchlight.service" \
  -a -f "$chroot_dir/lib/systemd/system/hatchlight-inputd.service" \
  -a -f "$chroot_dir/lib/systemd/system/hatchlight-bench.service"
check "udev rules installed" test -f "$chroot_dir/lib/udev/rules.d/70-hatchlight.rules"
check "hatchlight-inputd runs" in_root /usr/bin/hatchlight-inputd --help

# The renderer, as the service user, headless (surfaceless EGL, Mesa llvmpipe).
say "hatchlight render --scene default --width 320 --height 180 --out /tmp/x"
if chroot --userspec=hatchlight:hatchlight "$chroot_dir" /usr/bin/env -i \
     PATH=/usr/bin:/bin HOME=/tmp LIBGL_ALWAYS_SOFTWARE=1 \
     /usr/bin/hatchlight render --scene default --width 320 --height 180 --out /tmp/x \
     >"$work/render.log" 2>&1; then
  say "ok: hatchlight render ran"
else
  cat "$work/render.log"; say "FAILED: hatchlight render"; failures=$((failures + 1))
fi
png="$chroot_dir/tmp/x/frame-0000.png"
check "the rendered PNG exists" test -s "$png"
check "it is a PNG" test "$(head -c 8 "$png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a

say "$(( $(date +%s) - started )) s"
if (( failures > 0 )); then say "FAILED: $failures check(s)"; exit 1; fi
say "passed"
