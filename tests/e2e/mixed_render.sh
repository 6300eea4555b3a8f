#!/bin/bash
# mode=mixed from an image sequence, end to end through `hatchlight render`: the shipped
# tabletop scene over three plate frames (made here by rendering that scene with the light
# swept, so each differs), five frames asked for. Checks: five PNGs; the three plate frames give
# three different pictures; after the sequence ends (loop = false) the last plate stays (frames
# 3 and 4 equal frame 2) and the end is said once. Then the kiosk (`hatchlight run`) on the same
# scene: when the sequence ends the plate is reported lost once and the last one stays on
# screen (two screenshots 1.5 s apart after the loss are equal, and equal the render's frame 2).
# usage: mixed_render.sh HATCHLIGHT SOURCE_DIR
set -euo pipefail
hatchlight=$1 source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; cat "$work/render.log" >&2 || true; exit 1; }

size=(--width 320 --height 180)
sed 's/^loop = true/loop = false/' "$source_dir/config/scenes/mixed/tabletop.toml" >"$work/tabletop.toml"
grep -q '^loop = false' "$work/tabletop.toml" || fail "could not turn looping off"
"$hatchlight" render --scene "$work/tabletop.toml" --set mode=normal "${size[@]}" --frames 3 \
  --sweep light.azimuth=200:260 --out "$work/tabletop" >/dev/null 2>&1 || fail "plates not rendered"

"$hatchlight" render --scene "$work/tabletop.toml" "${size[@]}" --frames 5 --out "$work/out" \
  >"$work/render.out" 2>"$work/render.log" || fail "mixed render failed"
cat "$work/render.out"
frames=("$work"/out/frame-*.png)
(( ${#frames[@]} == 5 )) || fail "expected 5 frames, got ${#frames[@]}"
cmp -s "${frames[0]}" "${frames[1]}" && fail "plate frames 0 and 1 gave the same picture"
cmp -s "${frames[1]}" "${frames[2]}" && fail "plate frames 1 and 2 gave the same picture"
cmp -s "${frames[2]}" "${frames[3]}" || fail "frame 3 is not the last plate's picture"
cmp -s "${frames[2]}" "${frames[4]}" || fail "frame 4 is not the last plate's picture"
ends=$(grep -c 'end of file' "$work/render.log" || true)
(( ends == 1 )) || fail "the end of the plate sequence was said $ends times, expected once"

socket=$work/control.sock
"$hatchlight" run --platform surfaceless "${size[@]}" --scene "$work/tabletop.toml" --socket "$socket" \
  >"$work/run.out" 2>"$work/run.log" &
renderer_pid=$!
trap 'kill "$renderer_pid" 2>/dev/null || true; rm -rf "$work"' EXIT
for _ in $(seq 100); do [[ -S $socket ]] && break; sleep 0.1; done
[[ -S $socket ]] || { cat "$work/run.log" >&2; fail "renderer did not open $socket"; }
for _ in $(seq 100); do grep -q 'no plate frame for' "$work/run.log" && break; sleep 0.1; done
grep -q 'no plate frame for' "$work/run.log" || { cat "$work/run.log" >&2; fail "the kiosk did not report the plate lost"; }
"$hatchlight" ctl --socket "$socket" screenshot "$work/lost-a.png" >/dev/null
sleep 1.5
"$hatchlight" ctl --socket "$socket" screenshot "$work/lost-b.png" >/dev/null
cmp -s "$work/lost-a.png" "$work/lost-b.png" || fail "the kiosk's picture changed while the plate was lost"
cmp -s "$work/lost-a.png" "${frames[2]}" || fail "the kiosk does not show the last plate"
losses=$(grep -c 'no plate frame for' "$work/run.log")
(( losses == 1 )) || fail "the plate loss was reported $losses times, expected once"
kill -TERM "$renderer_pid"; wait "$renderer_pid" || fail "renderer exited non-zero on SIGTERM"
echo "PASS"
