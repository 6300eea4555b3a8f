#!/bin/bash
# Fault: the renderer crashes (SIGKILL, leaving its socket file behind) and is restarted while
# the daemon plays input. The daemon keeps its mapped state, reconnects and resends it, so the
# new renderer ends in exactly the state the whole timeline gives.
# usage: renderer_restart.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3
source "$(dirname "$0")/common.sh"

start_renderer renderer1
timeline "$work/turning.timeline" knob0 +1 60 0.05   # 3 s, 60 detents of 2 deg: 35 -> 155
"$inputd" run --config "$source_dir/config/inputd.toml" --sim "$work/turning.timeline" \
  --socket "$socket" 2>"$work/inputd.log" &
inputd_pid=$!
# Kill it only once the daemon is connected and playing (a loaded machine may take seconds to
# start the daemon; killing first would test a plain start, not a reconnect).
for _ in $(seq 300); do grep -q 'connected to' "$work/inputd.log" && break; sleep 0.1; done
grep -q 'connected to' "$work/inputd.log" || fail "daemon did not connect to the first renderer"
sleep 0.5
kill -KILL "$renderer_pid"
wait "$renderer_pid" 2>/dev/null || true
renderer_pid=""
sleep 0.5
start_renderer renderer2

for _ in $(seq 300); do kill -0 "$inputd_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$inputd_pid" 2>/dev/null && fail "daemon did not finish after the renderer came back"
wait "$inputd_pid" || fail "daemon exited non-zero"
inputd_pid=""
grep -q 'lost the renderer' "$work/inputd.log" || fail "daemon did not notice the renderer going"
state=$(ctl get light.azimuth technique)
echo "restarted renderer: $(tr '\n' ' ' <<<"$state")"
[[ $state == $'light.azimuth=155\ntechnique=pcf' ]] \
  || fail "restarted renderer does not have the timeline's final state"
echo PASS
