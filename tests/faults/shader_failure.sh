#!/bin/bash
# Fault: a technique's shader does not build on this GPU (a real compile failure, injected
# with HATCHLIGHT_FAULT_SHADER). The kiosk starts anyway, says so once, and a visitor who
# selects that technique sees the next simpler one, exactly as it renders on its own.
# usage: shader_failure.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2
source "$(dirname "$0")/common.sh"

HATCHLIGHT_FAULT_SHADER=pcss_visibility.frag start_renderer renderer
ctl set technique=pcss >/dev/null || fail "set technique=pcss was refused"
status=$(ctl status)
grep -qx 'technique=pcf' <<<"$status" || fail "expected pcf shown for a broken pcss: $(grep technique <<<"$status")"
grep -qx 'techniques_unavailable=pcss' <<<"$status" || fail "status does not name the broken technique"
[[ $(grep -c "technique 'pcss' is unavailable: shader pcss_visibility.frag failed to compile" \
      "$work/renderer.log") == 1 ]] || fail "the failure was not logged exactly once"

state=$(ctl get light.azimuth light.elevation light.distance)
ctl screenshot "$work/shown.png" >/dev/null
set_args=(--set technique=pcf)
while read -r assignment; do set_args+=(--set "$assignment"); done <<<"$state"
"$hatchlight" render --width 160 --height 90 "${set_args[@]}" --out "$work/expected" >/dev/null 2>&1
cmp -s "$work/shown.png" "$work/expected/frame-0000.png" || fail "the fallback frame is not pcf's"
echo PASS
