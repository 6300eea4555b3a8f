#!/bin/bash
# Fault: the input daemon is killed (SIGKILL) while the renderer runs. The renderer keeps the
# last state and keeps serving; a new daemon reconnects and sends its full mapped state.
# usage: daemon_restart.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3
source "$(dirname "$0")/common.sh"
config=$source_dir/config/inputd.toml

start_renderer renderer
timeline "$work/turning.timeline" knob0 +1 400 0.025   # 10 s of turning
"$inputd" run --config "$config" --sim "$work/turning.timeline" --socket "$socket" \
  2>"$work/inputd1.log" &
inputd_pid=$!
sleep 1.5
devices=$(ctl status | sed -n 's/^devices=//p')
[[ $devices == *sim.timeline:connected* ]] || fail "status lists devices '$devices' while the daemon runs"
kill -KILL "$inputd_pid"
wait "$inputd_pid" 2>/dev/null || true
inputd_pid=""

before=$(ctl get light.azimuth light.elevation technique) || fail "renderer stopped answering"
echo "after the daemon was killed: $(tr '\n' ' ' <<<"$before")"
[[ $before != *"light.azimuth=35"$'\n'* ]] || fail "the daemon never moved the light before it was killed"
sleep 1
kill -0 "$renderer_pid" 2>/dev/null || fail "renderer died with the daemon"
[[ $(ctl status | sed -n 's/^devices=//p') == none ]] || fail "a dead daemon's devices are still listed"
[[ $(ctl get light.azimuth light.elevation technique) == "$before" ]] \
  || fail "renderer state changed with no daemon"
ctl screenshot "$work/shown.png" >/dev/null || fail "no screenshot without a daemon"

# The new daemon turns knob1 once; everything else it sends is its
# full state on connect (mapping initial values: azimuth 35, elevation 60, technique pcf).
printf '0.000 knob1 -1\n' >"$work/one.timeline"
timeout 20 "$inputd" run --config "$config" --sim "$work/one.timeline" --socket "$socket" \
  2>"$work/inputd2.log" || fail "restarted daemon exited non-zero"
after=$(ctl get light.azimuth light.elevation technique)
echo "after the restarted daemon: $(tr '\n' ' ' <<<"$after")"
[[ $after == $'light.azimuth=35\nlight.elevation=55\ntechnique=pcf' ]] \
  || fail "restarted daemon did not resend its full state"
grep -q 'connected to' "$work/inputd2.log" || fail "restarted daemon did not log its connection"
echo PASS
