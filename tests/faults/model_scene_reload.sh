#!/bin/bash
# A technician's reload (SIGHUP, hatchlight.toml's exhibit.scene changed) to a scene with a big
# model file: the import runs in a child process and the fitting and preparation on the load's
# worker thread, so the kiosk keeps drawing while it loads, then shows the model
# (`ctl status`: the scene, triangles=DRAWN/LOADED with both > 0). Frames come from attract
# mode's drift (a light step every 33 ms, no client needed), each recorded (`run --record`) so
# that the gaps between them are measured from the files' times: the largest gap while the
# model loaded must stay under 1 s (generous: CI is a loaded 2-core machine and a frame here is
# a few ms; 4 frame times where frames are slower, under a sanitizer) and under a third of the
# load's own time, which must be long enough (≥ 1.5 s) for that to mean something. A reload
# to a broken model file keeps the model scene and logs SCENE:LINE: object[i].model: PATH: …
# usage: model_scene_reload.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2
source "$(dirname "$0")/common.sh"

settings() {  # settings SCENE
  kiosk_settings \
    "[exhibit]\nscene = \"$1\"\n[attract]\nidle_minutes = 0.001\nazimuth_deg_per_s = 20.0\n"
}
now_ns() { date +%s%N; }

# A bumpy sphere as a scanner's binary STL: 2 · 700 · 299 = 418 600 facets (about 21 MB),
# each corner written once per facet, so the child's import welds 1.26 M corners.
python3 - "$work/scan.stl" <<'PY'
import math, struct, sys
rings, around = 300, 700
def point(ring, a):
    theta, phi = math.pi * ring / rings, 2 * math.pi * (a % around) / around
    r = 1.0 + 0.06 * math.sin(7 * theta) * math.cos(6 * phi)
    return (r * math.sin(theta) * math.cos(phi), r * math.cos(theta),
            -r * math.sin(theta) * math.sin(phi))
grid = [[point(ring, a) for a in range(around + 1)] for ring in range(rings + 1)]
facet = struct.Struct("<12fH")
out = []
for ring in range(rings):
    for a in range(around):
        p, q, s, t = grid[ring][a], grid[ring + 1][a], grid[ring][a + 1], grid[ring + 1][a + 1]
        if ring != 0: out.append(facet.pack(0, 0, 0, *p, *q, *s, 0))
        if ring != rings - 1: out.append(facet.pack(0, 0, 0, *s, *q, *t, 0))
with open(sys.argv[1], "wb") as f:
    f.write(b"model_scene_reload scan".ljust(80) + struct.pack("<I", len(out)) + b"".join(out))
PY
model_scene() {  # model_scene FILE MODEL
  printf '[camera]\neye_m = [0.0, 1.2, 3.0]\ntarget_m = [0.0, 0.5, 0.0]\n\n' >"$1"
  printf '[[object]]\nname = "floor"\nmesh = "plane"\nsize_x_m = 5.0\nsize_z_m = 5.0\n\n' >>"$1"
  printf '[[object]]\nname = "scan"\nmodel = "%s"\nfit_size_m = 1.0\nrest_on_floor = true\n' \
    "$2" >>"$1"
}
model_scene "$work/scan.toml" scan.stl

settings default
export HATCHLIGHT_CACHE_DIR=$work/cache  # a cache miss: the child imports the file
"$hatchlight" run --config "$work/hatchlight.toml" --record "$work/frames" \
  >"$work/renderer.out" 2>"$work/renderer.log" &
renderer_pid=$!
for _ in $(seq 300); do ctl status >/dev/null 2>&1 && break; sleep 0.1; done
ctl status >/dev/null || fail "renderer did not answer"
for _ in $(seq 100); do grep -q "attract mode: idle" "$work/renderer.log" && break; sleep 0.05; done
sleep 0.5  # some frames of the default exhibit first

settings "$work/scan.toml"
asked_ns=$(now_ns)
kill -HUP "$renderer_pid"
deadline=$((SECONDS + 150))  # generous: under ASan on a loaded machine the import is slow
p95_ms=0
while ((SECONDS < deadline)); do
  status=$(ctl status) || fail "renderer stopped answering during the load"
  p95=$(field frame_ms_p95 "$status")
  [[ -n $p95 ]] && p95_ms=$(awk -v a="$p95_ms" -v b="$p95" 'BEGIN { print (b > a ? b : a) }')
  [[ $(field scene_loading "$status") == none && $(field scene "$status") == "$work/scan.toml" ]] \
    && break
  sleep 0.1
done
shown_ns=$(now_ns)
[[ $(field scene "$status") == "$work/scan.toml" ]] \
  || fail "scene not switched: $(tr '\n' ' ' <<<"$status")"
triangles=$(field triangles "$status")
echo "shown: triangles=$triangles"
[[ $triangles =~ ^([0-9]+)/([0-9]+)$ ]] || fail "status triangles=$triangles"
((BASH_REMATCH[1] > 0 && BASH_REMATCH[2] >= 418600)) || fail "triangles=$triangles"
switched=$(grep "reload: exhibit.scene default -> $work/scan.toml" "$work/renderer.log") \
  || fail "switch not logged"
echo "$switched"
grep "model scan.stl" "$work/renderer.log" || true
load_ms=$(sed -n 's/.*(loaded in \([0-9.]*\) s;.*/\1/p' <<<"$switched" |
  awk '{ print int($1 * 1000) }')
((load_ms >= 1500)) || fail "the model loaded in ${load_ms} ms: too quick to measure a stall"

# The gaps between frames from the last one before the reload to the first one after the swap.
gaps=$(find "$work/frames" -name 'frame-*.png' -printf '%T@\n' | sort -n |
  awk -v from="$asked_ns" -v to="$shown_ns" '
    { t = $1 * 1e3 }   # ms
    t * 1e6 < from { before = t; next }
    { if (before == "") before = t
      if (t - before > gap) gap = t - before
      before = t; n++
      if (t * 1e6 > to) exit }
    END { printf "%d %d\n", gap, n }')
read -r gap_ms frames_during <<<"$gaps"
# Under 1 s, or 4 frames where frames are slower than 250 ms (a sanitizer build).
bound_ms=$(awk -v p95="$p95_ms" 'BEGIN { b = 4 * p95; print int(b > 1000 ? b : 1000) }')
echo "load ${load_ms} ms: ${frames_during} frames recorded, largest gap between frames" \
  "${gap_ms} ms (bound ${bound_ms} ms; frame p95 up to ${p95_ms} ms)"
((frames_during > 10)) || fail "only $frames_during frames were drawn while the model loaded"
((gap_ms < bound_ms)) || fail "the frame loop stalled ${gap_ms} ms while the model loaded"
((gap_ms * 3 < load_ms)) || fail "a ${gap_ms} ms stall in a ${load_ms} ms load"

# A broken model file: refused with the scene's line and field and the model's path; the model
# scene stays.
# An 80-byte header claiming 10 000 facets, and none of them.
printf '%-80s\x10\x27\x00\x00' 'binary STL cut off' >"$work/broken.stl"
model_scene "$work/broken.toml" broken.stl
settings "$work/broken.toml"
kill -HUP "$renderer_pid"
refused=""
for _ in $(seq 600); do
  refused=$(grep "keeping scene '$work/scan.toml'" "$work/renderer.log") && break
  sleep 0.05
done
[[ -n $refused ]] || fail "a broken model file was not refused"
echo "$refused"
grep -q "$work/broken.toml:13: object\[1\].model: broken.stl: " <<<"$refused" \
  || fail "the refusal does not name the scene's line, the field and the model"
status=$(ctl status) || fail "renderer died on a broken model"
[[ $(field scene "$status") == "$work/scan.toml" && $(field scene_loading "$status") == none ]] \
  || fail "a refused model changed the scene: $(tr '\n' ' ' <<<"$status")"
echo PASS
