#!/bin/bash
# technique=auto in the kiosk: with no bench table it shows pcf and says why; a table measured
# here by `hatchlight bench --config` (as hatchlight-bench.service runs it) is taken up on
# reload, and the kiosk then draws the technique it logs as chosen.
# usage: auto_technique.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2
source "$3/tests/faults/common.sh"

cat >"$work/hatchlight.toml" <<TOML
[display]
platform = "surfaceless"
width_px = 96
height_px = 54
[exhibit]
scene = "default"
[control]
socket = "$socket"
[attract]
idle_minutes = 0
[auto]
cache_dir = "$work/cache"
frame_budget_ms = 10000
TOML
"$hatchlight" run --config "$work/hatchlight.toml" >"$work/renderer.out" 2>"$work/renderer.log" &
renderer_pid=$!
for _ in $(seq 300); do ctl status >/dev/null 2>&1 && break; sleep 0.1; done
ctl set technique=auto >/dev/null || fail "set technique=auto was refused"
grep -qx 'technique=pcf' <<<"$(ctl status)" || fail "auto without a table should show pcf"
grep -q "technique=auto: .*not measured yet" "$work/renderer.log" || fail "auto did not say why it shows pcf"

"$hatchlight" bench --config "$work/hatchlight.toml" --quick --frames 2 --samples 4 \
  >"$work/bench.out" 2>"$work/bench.log" || fail "bench failed"
kill -HUP "$renderer_pid"
for _ in $(seq 100); do grep -q "technique=auto, soft light: " "$work/renderer.log" && break; sleep 0.1; done
chosen=$(grep -o "technique=auto, soft light: [a-z]*" "$work/renderer.log" | tail -1 | awk '{print $NF}')
[[ -n $chosen ]] || fail "the reload did not choose from the new table"
ctl set light.azimuth=50 >/dev/null  # a frame with the choice
shown=$(ctl status | sed -n 's/^technique=//p')
[[ $shown == "$chosen" ]] || fail "auto chose $chosen but shows $shown"
[[ $(ctl get technique) == "technique=auto" ]] || fail "the control state should still say auto"
"$hatchlight" bench --config "$work/hatchlight.toml" --quick --if-stale >"$work/bench2.out" 2>&1
grep -q "fresh, not measured again" "$work/bench2.out" || fail "--if-stale measured a fresh table again"
echo "PASS (auto chose $chosen)"
