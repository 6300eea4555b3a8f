#!/bin/bash
# A heavy scene loads beside the shown one: its file is read and its meshes made on a worker
# thread, so while a reload runs the kiosk keeps drawing and every `ctl status` is answered
# within max(2 frame times, 500 ms) more than twice an idle reply (generous: the longest piece left on the
# loop is one technique's first run on stand-in triangles, its shader compile), and the load's own
# longest piece on the loop, as logged, is within max(2 frame times, 500 ms). A scene past the scene
# totals is refused at once, with the numbers.
# usage: heavy_scene_reload.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2
source "$(dirname "$0")/common.sh"

settings() { kiosk_settings "[exhibit]\nscene = \"$1\"\n"; }  # settings SCENE
now_ms() { echo $(($(date +%s%N) / 1000000)); }

# Heavy to read, light to draw: 48 objects of 4096 written-out points (~4 MB of TOML; one
# triangle each), so the time goes to the worker's parse, not to GL.
heavy=$work/heavy.toml
awk 'BEGIN { srand(1); print "[camera]\neye_m = [0.0, 3.0, 6.0]"
  for (o = 0; o < 48; ++o) {
    printf "[[object]]\nmesh = \"triangles\"\ntriangles = [[0, 1, 2]]\nvertices_m = ["
    for (i = 0; i < 4096; ++i) printf "%s[%.5f, %.5f, %.5f]", (i ? ", " : ""), rand(), rand(), rand()
    print "]" } }' >"$heavy"

settings default
"$hatchlight" run --config "$work/hatchlight.toml" >"$work/renderer.out" 2>"$work/renderer.log" &
renderer_pid=$!
for _ in $(seq 300); do ctl status >/dev/null 2>&1 && break; sleep 0.1; done
ctl status >/dev/null || fail "renderer did not answer"
frames_before=$(field frames "$(ctl status)")
# What a reply costs here with nothing loading: mostly starting `ctl` (seconds on a loaded CI
# machine), so the bound below is counted on top of it.
idle_ms=0
for _ in 1 2 3; do
  start=$(now_ms)
  ctl status >/dev/null
  took=$(($(now_ms) - start))
  ((took > idle_ms)) && idle_ms=$took
done

settings "$heavy"
kill -HUP "$renderer_pid"
slowest_ms=0 replies=0 p95_ms=0
deadline=$((SECONDS + 60))
while ((SECONDS < deadline)); do
  ctl set light.azimuth=$((replies % 360)) >/dev/null  # something to draw meanwhile
  start=$(now_ms)
  status=$(ctl status) || fail "renderer stopped answering during the load"
  took=$(($(now_ms) - start))
  ((took > slowest_ms)) && slowest_ms=$took
  replies=$((replies + 1))
  [[ $(field scene_loading "$status") == none ]] && break
  p95_ms=$(field frame_ms_p95 "$status")
done
[[ $(field scene "$status") == "$heavy" ]] || fail "scene not switched: $(tr '\n' ' ' <<<"$status")"
bound_ms=$(awk -v p95="$p95_ms" -v idle="$idle_ms" 'BEGIN { b = 2 * p95; print int(2 * idle + (b > 500 ? b : 500)) }')
echo "$replies replies during the load, slowest ${slowest_ms} ms (bound ${bound_ms} ms)"
((replies > 1)) || fail "the load was over before a second reply: nothing was measured"
((slowest_ms <= bound_ms)) || fail "a reply took ${slowest_ms} ms while the scene loaded"
switched=$(grep "reload: exhibit.scene default -> $heavy" "$work/renderer.log") \
  || fail "switch not logged"
echo "$switched"
meanwhile=$(sed -n 's/.*; \([0-9]*\) frames drawn meanwhile.*/\1/p' <<<"$switched")
((meanwhile > 0)) || fail "no frame was drawn while the new scene loaded"
piece_ms=$(sed -n 's/.*longest piece on the frame loop \([0-9]*\) ms.*/\1/p' <<<"$switched")
piece_bound_ms=$(awk -v p95="$p95_ms" 'BEGIN { b = 2 * p95; print int(b > 500 ? b : 500) }')
[[ -n $piece_ms ]] || fail "the switch does not log its longest piece"
((piece_ms <= piece_bound_ms)) || fail "a piece of the load held the loop ${piece_ms} ms"

# Over the totals: two of the finest spheres. Refused while reading, before the second is made.
over=$work/over.toml
printf '[camera]\neye_m = [0, 2, 5]\n' >"$over"
for _ in 1 2; do
  printf '[[object]]\nmesh = "sphere"\nsegments_around = 1024\nrings = 512\n' >>"$over"
done
settings "$over"
start=$(now_ms)
kill -HUP "$renderer_pid"
refused=""
while (($(now_ms) - start < 30000)); do
  refused=$(grep "keeping scene '$heavy'" "$work/renderer.log") && break
  sleep 0.05
done
[[ -n $refused ]] || fail "a scene over the totals was not refused"
echo "refused in about $(($(now_ms) - start)) ms: $refused"
grep -q "over.toml:10: object\[1\].rings: the scene would have 2 097 152 triangles; at most 1 048 576" \
  <<<"$refused" || fail "the refusal does not give the line and the numbers"
status=$(ctl status) || fail "renderer died on a scene over the totals"
[[ $(field scene "$status") == "$heavy" ]] || fail "a refused scene changed the scene"
(($(field frames "$status") > frames_before)) || fail "no frames drawn"
echo PASS
