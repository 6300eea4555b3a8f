#!/bin/bash
# Bad input: a timeline far faster than the renderer's rate limit, 60 000 knob steps at 20 000
# a second (20 times the 1000 requests/s it allows a client). The daemon coalesces them into
# paced sets of absolute values, so the renderer refuses nothing, the daemon exits 0 and the
# light ends exactly where the timeline does.
# usage: burst_final_state.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3
source "$(dirname "$0")/common.sh"

start_renderer renderer
timeline "$work/burst.timeline" knob0 +1 60000 0.00005   # 3 s; 35 + 60000 x 2 deg wraps to 155
timeout 60 "$inputd" run --config "$source_dir/config/inputd.toml" --sim "$work/burst.timeline" \
  --socket "$socket" 2>"$work/inputd.log" || fail "daemon exited non-zero"
! grep -q 'rejected' "$work/inputd.log" || fail "the renderer rejected messages"
state=$(ctl get light.azimuth)
echo "after the burst: $state"
[[ $state == light.azimuth=155 ]] || fail "the renderer is not at the timeline's final value"
echo PASS
