#!/bin/bash
# Hard case: NaN, Inf and out-of-range values arriving over the control socket of a running
# renderer, as raw request lines (`hatchlight ctl` would refuse them before sending). Each is
# answered `error <seq> <key> <message>`; a `set` with one bad pair applies none; the state
# stays as it was, the renderer keeps drawing and the connection stays usable.
# usage: control_rejects_bad_values.sh HATCHLIGHT INPUTD SOURCE_DIR RAW_CONTROL_LINES
set -euo pipefail
hatchlight=$1 inputd=$2 raw=$4
source "$(dirname "$0")/common.sh"

start_renderer renderer
ctl set light.azimuth=40 light.elevation=30 pcf.taps=8 >/dev/null || fail "a good set was refused"
before=$(ctl get light.azimuth light.elevation pcf.taps technique)

lines=() expected=()
bad() {  # KEY PAIRS...: one request of these pairs, to be rejected naming KEY
  local key=$1
  shift
  lines+=("hatchlight/1 $(( ${#lines[@]} + 1 )) 0 set $*")
  expected+=("error $(( ${#expected[@]} + 1 )) $key ")
}
for value in nan NaN -nan inf -inf Infinity 1e999 -1e999 400 -0.5; do bad light.azimuth "light.azimuth=$value"; done
for value in nan inf 1e999 90.5; do bad light.elevation "light.elevation=$value"; done
for value in nan inf 1e3 65 0 8.5; do bad pcf.taps "pcf.taps=$value"; done
bad technique technique=NaN
bad light.elevation light.azimuth=100 light.elevation=nan   # all or nothing
mapfile -t replies < <("$raw" "$socket" "${lines[@]}")
[[ ${#replies[@]} == "${#lines[@]}" ]] || fail "${#replies[@]} replies to ${#lines[@]} requests"
for i in "${!lines[@]}"; do
  [[ ${replies[$i]} == "${expected[$i]}"* ]] || fail "'${lines[$i]}' got '${replies[$i]}'"
done

after=$(ctl get light.azimuth light.elevation pcf.taps technique)
[[ $after == "$before" ]] || fail "state changed: before [$before] after [$after]"
ctl screenshot "$work/after.png" >/dev/null || fail "no frame after the rejected values"
ctl set light.azimuth=41 >/dev/null || fail "the renderer does not take a good value after them"
echo PASS
