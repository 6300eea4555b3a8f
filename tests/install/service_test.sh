#!/bin/bash
# The two services as systemd runs them, under every line of their hardening: the .debs
# installed in a clean Debian 12 root, systemd booted there as PID 1 of new namespaces (a
# container without Docker or systemd-nspawn, which both need a systemd on the host), and the
# shipped units started, reloaded, crashed and driven end to end.
#
# usage: tests/install/service_test.sh BUILD_DIR   (as root; the .debs in
#        BUILD_DIR/install-test/debs, made by deploy/install-test.sh, which ctest runs first:
#        fixture hatchlight_debs)
#
# Checks, each naming what failed:
#  1. systemd-analyze security: both units' exposure ≤ 2.5 ("OK").
#  2. Both units, enabled by the packages, start at boot and report ready (Type=notify); the
#     renderer draws with
#     llvmpipe (no GPU here: platform auto picks surfaceless), the daemon finds none of its
#     devices.
#  3. The journal: `journalctl -p warning` shows exactly the daemon's absent devices (priority
#     4), nothing at err; no line carries a second timestamp.
#  4. Reload: `systemctl reload` re-reads each file; a broken inputd.toml is refused with its
#     FILE:LINE and the daemon keeps running.
#  5. End to end: with a drop-in that plays tests/e2e/short.timeline instead of the devices,
#     the knobs reach the renderer (light.azimuth changes) through the hardened units.
#  6. Faults: the renderer killed with SIGSEGV is restarted and the daemon reconnects; both
#     feed a 3 s watchdog for 8 s.
#  7. The maintainer scripts with systemd running: `apt-get remove` stops the daemon, installing
#     it again starts it.
# Exit status: 0 passed, 1 failed, 77 skipped (not root, no mirror, or no .debs).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
work="$build/install-test"
started=$(date +%s)

say() { echo "service-test: $*"; }
clean_root_skip() { say "SKIPPED: $*"; exit 77; }
# shellcheck source=deploy/clean-root.sh
source "$root/deploy/clean-root.sh"

debs=("$work"/debs/hatchlight-renderer_*.deb "$work"/debs/hatchlight-inputd_*.deb)
for deb in "${debs[@]}"; do
  [[ -f $deb ]] || clean_root_skip "no $deb (deploy/install-test.sh $build makes it)"
done

failures=0
check() {  # check DESCRIPTION COMMAND...: false when it failed, for `|| show ...`
  local what=$1; shift
  if "$@"; then say "ok: $what"; return 0; fi
  say "FAILED: $what"; failures=$((failures + 1)); return 1
}

# --- 1. the score, from the unit files as shipped ----------------------------------------
# check_scores DIR [RUNNER ...]: both units in DIR at exposure ≤ 2.5, systemd-analyze run
# through RUNNER (here, or inside the booted root).
check_scores() {
  local dir=$1 unit score
  shift
  for unit in hatchlight hatchlight-inputd; do
    score=$("$@" systemd-analyze security --offline=yes "$dir/$unit.service" 2>/dev/null \
              | sed -n 's/^→ Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p')
    check "$unit.service exposure $score ≤ 2.5" awk -v s="$score" 'BEGIN { exit !(s != "" && s <= 2.5) }' || :
  done
}
if command -v systemd-analyze >/dev/null; then
  check_scores "$root/deploy/systemd"
else
  say "no systemd-analyze here: the score is checked inside the root below"
fi

# --- the root: the packages and systemd ----------------------------------------------------
clean_root_prepare "$work"
clean_root_chroot
# In /root, not /tmp: the booted root gets a /tmp of its own.
mkdir -p "$clean_root/root/debs"
cp "${debs[@]}" "$clean_root/root/debs/"
inside_debs=()
for deb in "${debs[@]}"; do inside_debs+=("/root/debs/${deb##*/}"); done
say "apt-get install systemd dbus ${debs[*]##*/}"
install() { clean_root_run apt-get install -y -qq --no-install-recommends systemd dbus "${inside_debs[@]}"; }
if ! install >"$work/service-apt.log" 2>&1; then
  clean_root_run apt-get update -qq >>"$work/service-apt.log" 2>&1
  install >>"$work/service-apt.log" 2>&1 || { tail -n 30 "$work/service-apt.log"; say "FAILED: apt-get install"; exit 1; }
fi
rm -f "$clean_root/usr/sbin/policy-rc.d"
# The container's console is this test's log; nothing in it asks for a login.
clean_root_run systemctl mask -q console-getty.service getty@tty1.service systemd-logind.service
# hatchlight-bench.service measures on the GPU's render node (--platform device): none here.
clean_root_run systemctl mask -q hatchlight-bench.service
cp "$root/tests/e2e/short.timeline" "$clean_root/etc/hatchlight/test.timeline"

# --- boot: systemd as PID 1 in new PID, mount, UTS and IPC namespaces ----------------------
boot_log="$work/service-boot.log"
# The namespace's own mounts (proc, sys, dev, run, tmp) vanish with it; the root is pivoted
# to, so nothing of this machine's / is reachable from inside.
setsid unshare --pid --fork --mount --uts --ipc --propagation private bash -c '
  set -e
  r=$1
  mount --bind "$r" "$r"
  mount -t proc proc "$r/proc"
  mount --rbind /sys "$r/sys"
  mount --rbind /dev "$r/dev"
  mount -t tmpfs tmpfs "$r/run"
  mount -t tmpfs tmpfs "$r/tmp"
  cd "$r"
  mkdir -p .oldroot
  pivot_root . .oldroot
  umount -l /.oldroot
  exec env container=hatchlight-test /lib/systemd/systemd --log-target=console --log-level=notice
' boot "$clean_root" >"$boot_log" 2>&1 &
unshare_pid=$!
init_pid=""
stop_container() {
  [[ -n $init_pid ]] && kill -KILL "$init_pid" 2>/dev/null || true
  wait "$unshare_pid" 2>/dev/null || true
  clean_root_cleanup
}
trap stop_container EXIT
for _ in $(seq 100); do
  # unshare's one child is systemd once it has exec'd (no pgrep: procps may be absent here).
  child=$(cat "/proc/$unshare_pid/task/$unshare_pid/children" 2>/dev/null || true)
  child=${child%% *}
  [[ -n $child && $(cat "/proc/$child/comm" 2>/dev/null) == systemd ]] && init_pid=$child
  [[ -n $init_pid ]] && break
  sleep 0.1
done
[[ -n $init_pid ]] || { cat "$boot_log"; say "FAILED: systemd did not start"; exit 1; }
inside() { nsenter -t "$init_pid" -m -p -u -i -- "$@"; }
for _ in $(seq 600); do
  state=$(inside systemctl is-system-running 2>/dev/null || true)
  [[ $state == running || $state == degraded ]] && break
  sleep 0.1
done
say "systemd in the root: $state ($(($(date +%s) - started)) s)"
[[ $state == running || $state == degraded ]] || { cat "$boot_log"; say "FAILED: systemd did not finish booting"; exit 1; }

if ! command -v systemd-analyze >/dev/null; then
  check_scores /lib/systemd/system inside
fi

active() { [[ $(inside systemctl is-active "$1" 2>/dev/null) == active ]]; }
journal() { inside journalctl --no-pager -q -o cat "$@"; }
ctl() { inside /usr/bin/hatchlight ctl --socket /run/hatchlight/control.sock "$@"; }
wait_until() {  # wait_until SECONDS COMMAND...: polls COMMAND every 0.2 s
  local deadline=$(($(date +%s) + $1)); shift
  until "$@"; do (( $(date +%s) < deadline )) || return 1; sleep 0.2; done
}
show_unit() { inside systemctl status --no-pager -l "$1" | tail -n 20 || true; }

# --- 2. started at boot, as the packages enabled them ----------------------------------------
for unit in hatchlight.service hatchlight-inputd.service; do
  check "$unit enabled by its package" test "$(inside systemctl is-enabled "$unit")" == enabled || :
  check "$unit active after boot (ready under its hardening)" active "$unit" || show_unit "$unit"
done
devices_absent() { ctl status | grep -q '^devices=.*gpio.knob0:absent'; }
check "the daemon reports its devices to the renderer" wait_until 10 devices_absent || :

# --- 3. the journal ---------------------------------------------------------------------------
warnings=$(journal -p warning -u hatchlight.service -u hatchlight-inputd.service)
expected=$(printf 'inputd: %s absent; waiting for it\n' gpio.knob0 hid.dial evdev.powermate evdev.rotary)
check "journalctl -p warning shows exactly the four absent devices" test "$warnings" == "$expected" \
  || printf '%s\n' "--- journalctl -p warning:" "$warnings"
check "nothing at err" test -z "$(journal -p err -u hatchlight.service -u hatchlight-inputd.service)" || :
info=$(journal -p info -u hatchlight-inputd.service)
check "info lines reach the journal at their priority" grep -q 'inputd: connected to /run/hatchlight/control.sock' <<<"$info" || :
no_timestamps() { ! grep -qE '^\[?[0-9]{4}-[0-9]{2}-[0-9]{2}' <<<"$info"; }
check "no line carries a second timestamp" no_timestamps || :

# --- 4. reload ------------------------------------------------------------------------------
logged() { journal -u "$1" | grep -q -- "$2"; }  # logged UNIT TEXT
inside systemctl reload hatchlight-inputd.service || :
check "reload re-reads inputd.toml" \
  wait_until 10 logged hatchlight-inputd.service "reload: /etc/hatchlight/inputd.toml re-read" || :
cp "$clean_root/etc/hatchlight/inputd.toml" "$work/inputd.toml.good"
printf '\n[input.broken]\nkey = "no.such.key"\n' >>"$clean_root/etc/hatchlight/inputd.toml"
inside systemctl reload hatchlight-inputd.service || :
refused() { journal -p err -u hatchlight-inputd.service | grep -q '^reload: /etc/hatchlight/inputd.toml:[0-9]*: .*keeping the running settings'; }
check "a broken inputd.toml is refused with FILE:LINE" wait_until 10 refused || :
check "the daemon keeps running after the refused reload" active hatchlight-inputd.service || :
cp "$work/inputd.toml.good" "$clean_root/etc/hatchlight/inputd.toml"
inside systemctl reload hatchlight.service || :
check "systemctl reload hatchlight re-reads hatchlight.toml" \
  wait_until 10 logged hatchlight.service "reload: settings unchanged" || :

# --- 5. end to end through the hardened units -----------------------------------------------
mkdir -p "$clean_root/etc/systemd/system/hatchlight-inputd.service.d"
cat >"$clean_root/etc/systemd/system/hatchlight-inputd.service.d/test.conf" <<'EOF'
[Service]
ExecStart=
ExecStart=/usr/bin/hatchlight-inputd run --config /etc/hatchlight/inputd.toml --socket /run/hatchlight/control.sock --sim /etc/hatchlight/test.timeline --loop
WatchdogSec=3
EOF
mkdir -p "$clean_root/etc/systemd/system/hatchlight.service.d"
printf '[Service]\nWatchdogSec=3\n' >"$clean_root/etc/systemd/system/hatchlight.service.d/test.conf"
inside systemctl daemon-reload
before=$(ctl get light.azimuth)
inside systemctl restart hatchlight.service hatchlight-inputd.service || true
moved() { [[ $(ctl get light.azimuth 2>/dev/null) != "$before" ]]; }
check "the timeline's knob turns move the light ($before → …)" wait_until 20 moved || :
say "light now $(ctl get light.azimuth 2>/dev/null || echo '?')"

# --- 6. faults --------------------------------------------------------------------------------
sleep 8
fed() { active "$1" && ! logged "$1" "Watchdog timeout"; }
check "the renderer feeds a 3 s watchdog for 8 s" fed hatchlight.service || :
check "the daemon feeds a 3 s watchdog for 8 s" fed hatchlight-inputd.service || :
renderer_pid=$(inside systemctl show -P MainPID hatchlight.service)
inside systemctl kill -s SEGV hatchlight.service || :
restarted() { active hatchlight.service && [[ $(inside systemctl show -P MainPID hatchlight.service) != "$renderer_pid" ]]; }
check "the crashed renderer is restarted" wait_until 20 restarted || :
reconnected() { ctl status 2>/dev/null | grep -q '^devices='; }
check "the daemon reconnects to the new renderer" wait_until 20 reconnected || :

# --- 7. remove and install again, with systemd running ---------------------------------------
rm -rf "$clean_root/etc/systemd/system/hatchlight-inputd.service.d"
inside systemctl daemon-reload
apt_inside() { inside env DEBIAN_FRONTEND=noninteractive apt-get -y -qq "$@" >>"$work/service-apt.log" 2>&1; }
apt_inside remove hatchlight-inputd || :
inactive() { ! active "$1"; }
check "apt-get remove stopped the daemon" inactive hatchlight-inputd.service || :
check "the renderer kept running" active hatchlight.service || :
apt_inside install --no-install-recommends "${inside_debs[1]}" || :
check "installing it again started the daemon" wait_until 20 active hatchlight-inputd.service || :

if (( failures > 0 )); then
  say "--- journal of both units"
  inside journalctl --no-pager -q -u hatchlight.service -u hatchlight-inputd.service | tail -n 80
  say "FAILED: $failures check(s) ($(($(date +%s) - started)) s)"
  exit 1
fi
say "PASSED ($(($(date +%s) - started)) s)"
