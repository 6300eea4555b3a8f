#!/bin/bash
# Hostile but legal load on the control socket of a running renderer (issue 20):
# 1. One client keeps 300 screenshots outstanding while it reads steadily, eight others send
#    screenshot requests without ever reading: the renderer's peak RSS (VmHWM) stays within
#    1.5 x the idle kiosk's, the steady reader keeps getting screenshots, status still answers.
# 2. (root only: it connects as another user) 32 silent connections of uid 65534 hold every
#    slot: `ctl status` from our uid (privileged) still gets in and the idlest holder is told
#    why it was dropped; a 33rd unprivileged `ctl` is refused and prints the renderer's reason.
# usage: control_under_load.sh HATCHLIGHT INPUTD SOURCE_DIR CONTROL_LOAD
set -euo pipefail
hatchlight=$1 inputd=$2 load=$4
source "$(dirname "$0")/common.sh"

vm_hwm_kb() { awk '/^VmHWM:/ { print $2 }' "/proc/$renderer_pid/status"; }

printf '[control]\ngroup = "nogroup"\n' >"$work/hatchlight.toml"  # uid 65534's group may connect
chmod o+x "$work"                                                  # and reach the socket
start_renderer renderer --config "$work/hatchlight.toml"
ctl screenshot "$work/idle.png" >/dev/null || fail "no screenshot from the idle kiosk"
idle_kb=$(vm_hwm_kb)

flooders=()
for _ in $(seq 8); do
  "$load" flood "$socket" 2 >/dev/null &
  flooders+=($!)
done
reader=$("$load" screenshots "$socket" 300 2)
wait "${flooders[@]}"
peak_kb=$(vm_hwm_kb)
echo "VmHWM: idle ${idle_kb} kB, after the load ${peak_kb} kB; the steady reader: $reader"
((peak_kb * 2 <= idle_kb * 3)) || fail "peak RSS ${peak_kb} kB is over 1.5 x the idle ${idle_kb} kB"
[[ $reader =~ pngs=([0-9]+) ]] && ((BASH_REMATCH[1] >= 2)) ||
  fail "the steady reader got no screenshots one after another: $reader"
ctl status >/dev/null || fail "no status after the load"

if [[ $(id -u) != 0 ]]; then
  echo "PASS (memory; the lockout half needs root to connect as another user)"
  exit 0
fi
as_nobody() { setpriv --reuid=65534 --regid=65534 --clear-groups "$@"; }
as_nobody "$load" hold "$socket" 32 >"$work/holders.out" &
for _ in $(seq 50); do grep -q '^held 32' "$work/holders.out" && break; sleep 0.1; done
sleep 0.5  # the renderer accepts them
status=$(ctl status) || fail "ctl status was locked out by 32 idle connections"
grep -qx 'clients=32' <<<"$status" || fail "expected 32 clients: $(grep clients <<<"$status")"
for _ in $(seq 20); do grep -q 'error 0 clients dropped' "$work/holders.out" && break; sleep 0.1; done
grep -qE '^[0-9]+: error 0 clients dropped to make room for a privileged client$' \
  "$work/holders.out" || fail "the dropped holder was not told why: $(cat "$work/holders.out")"

as_nobody "$load" hold "$socket" 1 >"$work/holder33.out" &  # all 32 slots held again
sleep 0.3
if refused=$(as_nobody "$hatchlight" ctl --socket "$socket" status 2>&1); then
  fail "an unprivileged ctl got a slot on a full renderer: $refused"
fi
[[ $refused == "hatchlight ctl: the renderer refused: clients: too many clients (32)" ]] ||
  fail "the refused ctl printed: $refused"
echo PASS
