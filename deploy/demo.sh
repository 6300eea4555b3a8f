#!/bin/bash
# The main job, headless: the default exhibit rendered surfaceless while the built-in
# simulated knob (config/sim/default.timeline) turns the light through the input daemon.
# Frames go to out/demo/frames/frame-NNNN.png; the renderer's last line is the summary.
# usage: deploy/demo.sh [OUT_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/build.sh"
out=${1:-$root/out/demo}
rm -rf "$out"
mkdir -p "$out"
socket=$out/control.sock
hatchlight=$root/build/render/hatchlight
inputd=$root/build/firmware-host/inputd/hatchlight-inputd

"$hatchlight" run --platform surfaceless --width 1280 --height 720 --socket "$socket" \
  --record "$out/frames" >"$out/summary.txt" 2>"$out/renderer.log" &
renderer=$!
trap 'kill $renderer 2>/dev/null || true' EXIT
for _ in $(seq 100); do [[ -S $socket ]] && break; sleep 0.1; done
"$inputd" run --config "$root/config/inputd.toml" --sim "$root/config/sim/default.timeline" \
  --socket "$socket" 2>"$out/inputd.log"
kill -TERM "$renderer"
wait "$renderer"
trap - EXIT
echo "frames in $out/frames"
cat "$out/summary.txt"
