#!/bin/bash
# Fault: the display (or the GPU context) is lost under the running kiosk, simulated with
# HATCHLIGHT_FAULT_DISPLAY_LOST_AFTER at the third frame presented. The renderer must not hang
# or crash: it says why, removes its socket and exits with status 3, so that systemd
# (Restart=on-failure) starts it afresh.
# usage: display_lost.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2
source "$(dirname "$0")/common.sh"

HATCHLIGHT_FAULT_DISPLAY_LOST_AFTER=3 start_renderer renderer
for azimuth in 10 20 30 40 50; do ctl set "light.azimuth=$azimuth" >/dev/null 2>&1 || break; sleep 0.05; done
status=0
timeout 20 tail --pid="$renderer_pid" -f /dev/null || fail "renderer still running after losing its display"
wait "$renderer_pid" || status=$?
renderer_pid=""
echo "renderer exit status: $status"
(( status == 3 )) || fail "expected exit status 3 after the display was lost, got $status"
grep -q "display lost at frame 3.*exiting (status 3)" "$work/renderer.log" || fail "the loss was not logged"
[[ ! -e $socket ]] || fail "the control socket was left behind"
grep -q '^frames=' "$work/renderer.out" || fail "no summary line"
echo PASS
