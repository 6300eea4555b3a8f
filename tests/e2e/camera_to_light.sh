#!/bin/bash
# End to end with a camera: a synthetic camera (known flashlight path, distractors, dropped
# frames) → tracker → hatchlight-inputd → control socket → hatchlight run → frames. Checks: the
# light follows the flashlight (it moves, within the camera's view); the camera is listed
# connected; when frames stop (3–6 s) the daemon says so once, the renderer lists the camera
# absent and the light stays put; when frames return the light follows again.
# usage: camera_to_light.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3
work=$(mktemp -d)
renderer_pid="" inputd_pid=""
cleanup() {
  [[ -n $inputd_pid ]] && kill "$inputd_pid" 2>/dev/null || true
  [[ -n $renderer_pid ]] && kill "$renderer_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; echo "--- inputd log" >&2; cat "$work/inputd.log" >&2 || true; exit 1; }

socket=$work/control.sock
"$hatchlight" run --platform surfaceless --width 320 --height 180 --socket "$socket" \
  --record "$work/frames" >"$work/renderer.out" 2>"$work/renderer.log" &
renderer_pid=$!
for _ in $(seq 100); do [[ -S $socket ]] && break; sleep 0.1; done
[[ -S $socket ]] || { cat "$work/renderer.log" >&2; fail "renderer did not open $socket"; }

ctl() { "$hatchlight" ctl --socket "$socket" "$@"; }
light() { ctl get light.azimuth light.elevation | tr '\n' ' '; }
devices() { ctl status | sed -n 's/^devices=//p'; }
start=$(date +%s.%N)
since() { awk -v s="$start" -v n="$(date +%s.%N)" 'BEGIN { printf "%.2f", n - s }'; }
until_t() { while awk -v t="$1" -v s="$start" -v n="$(date +%s.%N)" 'BEGIN { exit !(n - s < t) }'; do sleep 0.05; done; }

"$inputd" run --config "$source_dir/tests/e2e/camera.toml" --socket "$socket" 2>"$work/inputd.log" &
inputd_pid=$!

# Following: two samples a second apart differ, and stay in the camera's view (pose yaw 180,
# pitch 35, ~65° wide: azimuth within 180 ± 40, elevation clamped to [5, 85]).
until_t 1.0; a=$(light); d1=$(devices)
until_t 2.0; b=$(light)
echo "t=1 s: $a  t=2 s: $b  devices=$d1"
[[ $d1 == *camera.flashlight:connected* ]] || fail "camera not listed connected: $d1"
[[ $a != "$b" ]] || fail "light did not move between 1 and 2 s: $a"
read -r az el < <(sed 's/light.azimuth=//; s/light.elevation=//' <<<"$b")
awk -v a="$az" -v e="$el" 'BEGIN { exit !(a > 140 && a < 220 && e >= 5 && e <= 85) }' \
  || fail "light $b is outside the camera's view"

# Lost: frames stop at 3 s; after the 0.5 s timeout the camera is absent and the light stays.
until_t 4.2; lost_a=$(light); d2=$(devices)
until_t 5.4; lost_b=$(light)
echo "t=4.2 s: $lost_a devices=$d2  t=5.4 s: $lost_b"
[[ $d2 == *camera.flashlight:absent* ]] || fail "camera not listed absent during the gap: $d2"
[[ $lost_a == "$lost_b" ]] || fail "light moved while the camera was lost: $lost_a → $lost_b"
(( $(grep -c 'no frame for 500 ms' "$work/inputd.log") == 1 )) || fail "loss not reported exactly once"

# Recovered: frames return at 6 s.
until_t 7.0; back_a=$(light); d3=$(devices)
until_t 8.0; back_b=$(light)
echo "t=7 s: $back_a devices=$d3  t=8 s: $back_b"
[[ $d3 == *camera.flashlight:connected* ]] || fail "camera not listed connected after frames returned: $d3"
[[ $back_a != "$back_b" && $back_a != "$lost_b" ]] || fail "light did not follow after recovery"
grep -q 'frames again' "$work/inputd.log" || fail "recovery not reported"

kill -TERM "$inputd_pid"; wait "$inputd_pid" || fail "inputd exited non-zero on SIGTERM"; inputd_pid=""
frames=("$work"/frames/frame-*.png)
(( ${#frames[@]} >= 10 )) || fail "only ${#frames[@]} frames drawn"
cmp -s "${frames[0]}" "${frames[-1]}" && fail "first and last frames are identical"
echo "frames drawn: ${#frames[@]}"
kill -TERM "$renderer_pid"; wait "$renderer_pid" || fail "renderer exited non-zero on SIGTERM"; renderer_pid=""
cat "$work/renderer.out"
echo "PASS"
