#!/bin/bash
# `ctl set scene=`: the new scene loads beside the shown one and is swapped in between frames;
# the asking client's reply waits for the load, every other request is answered meanwhile and
# frames keep being drawn. A scene that does not load leaves the shown one and answers
# `error <seq> scene …`; a reload (SIGHUP) whose exhibit.scene is unchanged keeps the scene set
# at run time.
# usage: scene_at_run_time.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3
source "$(dirname "$0")/common.sh"

kiosk_settings
# Slow to read, light to draw (as heavy_scene_reload.sh): 6 objects of 4096 written-out points.
heavy=$work/heavy.toml
awk 'BEGIN { srand(1); print "[camera]\neye_m = [0.0, 3.0, 6.0]"
  for (o = 0; o < 6; ++o) {
    printf "[[object]]\nmesh = \"triangles\"\ntriangles = [[0, 1, 2]]\nvertices_m = ["
    for (i = 0; i < 4096; ++i) printf "%s[%.5f, %.5f, %.5f]", (i ? ", " : ""), rand(), rand(), rand()
    print "]" } }' >"$heavy"

"$hatchlight" run --config "$work/hatchlight.toml" >"$work/renderer.out" 2>"$work/renderer.log" &
renderer_pid=$!
for _ in $(seq 300); do ctl status >/dev/null 2>&1 && break; sleep 0.1; done
frames_before=$(field frames "$(ctl status)") || fail "renderer did not answer"

# 1. A good scene, with a pair that applies at once and again over the new scene, while a
# visitor turns a knob (the daemon's knob0, 100 detents/s).
timeline "$work/turning.timeline" knob0 +1 1000 0.01
"$inputd" run --config "$source_dir/config/inputd.toml" --sim "$work/turning.timeline" \
  --socket "$socket" 2>"$work/inputd.log" &
inputd_pid=$!
sleep 0.3
ctl --timeout-ms 60000 set scene="$heavy" light.elevation=20 >"$work/set.out" 2>"$work/set.err" &
set_pid=$!
replies=0 loading_seen=0
while kill -0 "$set_pid" 2>/dev/null; do
  status=$(ctl status) || fail "renderer stopped answering during the load"
  [[ $(field scene_loading "$status") == "$heavy" ]] && loading_seen=$((loading_seen + 1))
  replies=$((replies + 1))
done
wait "$set_pid" || fail "set scene= failed: $(cat "$work/set.err")"
[[ $(cat "$work/set.out") == "scene=$heavy" ]] || fail "set scene= answered '$(cat "$work/set.out")'"
status=$(ctl status)
[[ $(field scene "$status") == "$heavy" ]] || fail "scene not shown: $(tr '\n' ' ' <<<"$status")"
# Drawn/loaded: six one-triangle objects, no model to simplify.
[[ $(field triangles "$status") == 6/6 ]] || fail "status triangles=$(field triangles "$status")"
[[ $(ctl get light.elevation) == light.elevation=20 ]] || fail "the set's other pair was not carried over"
kill -TERM "$inputd_pid" 2>/dev/null || true; wait "$inputd_pid" 2>/dev/null || true
inputd_pid=""
ctl set light.azimuth=200 >/dev/null
switched=$(grep "control: scene default -> $heavy" "$work/renderer.log") || fail "switch not logged"
echo "$replies statuses answered while the set scene= waited ($loading_seen saw it loading)"
echo "$switched"
# The loop draws only what a request changed: frames drawn during the load are the knob's sets,
# answered meanwhile (how many statuses a loaded machine's `ctl` gets in is only reported).
meanwhile=$(sed -n 's/.*; \([0-9]*\) frames drawn meanwhile.*/\1/p' <<<"$switched")
((meanwhile > 0)) || fail "no frame was drawn while the new scene loaded"

# 2. A broken scene: refused with the file, line and field; the shown scene stays.
printf '[camera]\neye_m = [0, 2, 5]\n[[object]]\nmesh = "sphere"\nrings = "many"\n' >"$work/broken.toml"
if ctl --timeout-ms 30000 set scene="$work/broken.toml" 2>"$work/broken.err"; then
  fail "a broken scene was accepted"
fi
cat "$work/broken.err"
grep -q "^hatchlight ctl: error: scene: $work/broken.toml:5: object\[0\].rings: .*; keeping scene '$heavy'" \
  "$work/broken.err" || fail "the refusal does not name the file, line and field"
ctl --timeout-ms 30000 set scene=no_such_scene 2>"$work/unknown.err" && fail "an unknown scene was accepted"
grep -q "error: scene: scene 'no_such_scene': no scenes/no_such_scene.toml" "$work/unknown.err" \
  || fail "unknown scene: $(cat "$work/unknown.err")"
ctl set scene=default light.azimuth=400 2>"$work/pair.err" && fail "a bad pair beside scene= was accepted"
grep -q "light.azimuth: out of range" "$work/pair.err" || fail "bad pair: $(cat "$work/pair.err")"
status=$(ctl status)
[[ $(field scene "$status") == "$heavy" && $(field scene_loading "$status") == none ]] \
  || fail "a refused scene changed the scene: $(tr '\n' ' ' <<<"$status")"
[[ $(ctl get light.azimuth) == light.azimuth=200 ]] || fail "a refused scene changed the controls"
(($(field frames "$status") > frames_before)) || fail "no frames drawn"

# 3. SIGHUP with exhibit.scene unchanged keeps the scene set at run time.
kill -HUP "$renderer_pid"
for _ in $(seq 100); do grep -q "keeping scene '$heavy' (set at run time)" "$work/renderer.log" && break; sleep 0.05; done
grep -q "keeping scene '$heavy' (set at run time)" "$work/renderer.log" || fail "reload did not say it keeps the scene"
[[ $(field scene "$(ctl status)") == "$heavy" ]] || fail "a reload replaced the scene set at run time"
echo PASS
