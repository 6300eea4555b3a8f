#!/bin/bash
# Operations: SIGHUP re-reads the settings file without dropping frames. While a visitor turns
# a knob, the technician switches the scene and reloads: the old scene keeps drawing and
# answering until the new one is complete, then the new one is shown, exactly as a fresh
# render of it. A reload with a broken file or an unknown scene keeps everything as it was.
# usage: config_reload.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3
source "$(dirname "$0")/common.sh"

settings() { kiosk_settings "[exhibit]\nscene = \"$1\"\n"; }  # settings SCENE

settings default
"$hatchlight" run --config "$work/hatchlight.toml" >"$work/renderer.out" 2>"$work/renderer.log" &
renderer_pid=$!
for _ in $(seq 300); do ctl status >/dev/null 2>&1 && break; sleep 0.1; done
ctl status >/dev/null || fail "renderer did not answer"

timeline "$work/turning.timeline" knob0 +1 600 0.01   # 6 s of turning, 100 detents/s
"$inputd" run --config "$source_dir/config/inputd.toml" --sim "$work/turning.timeline" \
  --socket "$socket" 2>"$work/inputd.log" &
inputd_pid=$!
sleep 0.5

new_scene=analytic/sphere_over_plane
settings "$new_scene"
kill -HUP "$renderer_pid"
deadline=$((SECONDS + 60))  # generous: a loaded CI machine compiles slowly
while (( SECONDS < deadline )); do
  status=$(ctl status) || fail "renderer stopped answering during the reload"
  [[ $(field scene_loading "$status") == none && $(field scene "$status") == "$new_scene" ]] && break
  sleep 0.02
done
[[ $(field scene "$status") == "$new_scene" ]] || fail "scene not switched: $(tr '\n' ' ' <<<"$status")"
switched=$(grep "reload: exhibit.scene default -> $new_scene" "$work/renderer.log") \
  || fail "switch not logged"
echo "$switched"
# Knob turns arrive every 10 ms; the old scene must have drawn them while the new one loaded.
meanwhile=$(sed -n 's/.*; \([0-9]*\) frames drawn meanwhile.*/\1/p' <<<"$switched")
(( meanwhile > 0 )) || fail "no frame was drawn while the new scene loaded"

wait "$inputd_pid" || fail "inputd exited non-zero"
inputd_pid=""
state=$(ctl get light.azimuth light.elevation technique)
ctl screenshot "$work/shown.png" >/dev/null
set_args=()
while read -r assignment; do set_args+=(--set "$assignment"); done <<<"$state"
"$hatchlight" render --scene "$new_scene" --width 160 --height 90 "${set_args[@]}" \
  --out "$work/expected" >/dev/null 2>&1
cmp -s "$work/shown.png" "$work/expected/frame-0000.png" \
  || fail "after the reload the screen differs from a fresh render of the new scene"

# Bad reloads change nothing.
# Each file stays until the renderer has said what it made of it: two SIGHUPs close together
# are one signal, and a slow renderer (under ASan) would read only the second file.
wait_for_log() {
  local deadline=$((SECONDS + 30))
  while (( SECONDS < deadline )); do grep -q "$1" "$work/renderer.log" && return 0; sleep 0.05; done
  return 1
}
printf '[exhibit\nscene = "default"\n' >"$work/hatchlight.toml"
kill -HUP "$renderer_pid"
wait_for_log "hatchlight.toml:1:.*keeping the current settings" \
  || fail "a broken settings file was not reported with its line"
rm "$work/hatchlight.toml" && mkdir "$work/hatchlight.toml"  # read as empty, it meant scene default
kill -HUP "$renderer_pid"
wait_for_log "hatchlight.toml: is a directory, not a file; keeping the current settings" \
  || fail "a directory as the settings file was not refused by its kind"
rmdir "$work/hatchlight.toml"
settings no_such_scene
kill -HUP "$renderer_pid"
wait_for_log "keeping scene '$new_scene'" || true
grep -q "no_such_scene.*keeping scene '$new_scene'" "$work/renderer.log" \
  || fail "an unknown scene was not reported"
status=$(ctl status) || fail "renderer died on a bad reload"
[[ $(field scene "$status") == "$new_scene" && $(field scene_loading "$status") == none ]] \
  || fail "a bad reload changed the scene: $(tr '\n' ' ' <<<"$status")"
[[ $(ctl get light.azimuth light.elevation technique) == "$state" ]] || fail "a bad reload changed the state"
echo PASS
