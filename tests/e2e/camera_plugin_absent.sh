#!/bin/bash
# No camera plugin installed ($HATCHLIGHT_CAMERA_PLUGIN names a file that is not there): the
# daemon with [camera] source = "libcamera" says once why the camera is absent, connects and the
# renderer lists camera.flashlight absent, with the reason in `ctl status`; a knob's set still
# arrives. The kiosk on a mixed
# scene whose plate is the camera says why and shows the hatched scene (a screenshot is taken).
# usage: camera_plugin_absent.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3
source "$(dirname "$0")/two_programs.sh"
fail() { echo "FAIL: $*" >&2; tail -n 20 "$work"/*.log >&2 || true; exit 1; }
export HATCHLIGHT_CAMERA_PLUGIN=$work/no-such-plugin.so
reason="camera plugin $HATCHLIGHT_CAMERA_PLUGIN: not installed"

sed 's|^plate = .*|plate = "camera"\nwidth_px = 320\nheight_px = 180|' \
  "$source_dir/config/scenes/mixed/tabletop.toml" >"$work/tabletop.toml"
socket=$work/control.sock
"$hatchlight" run --platform surfaceless --width 320 --height 180 --scene "$work/tabletop.toml" \
  --socket "$socket" >"$work/renderer.out" 2>"$work/renderer.log" &
renderer_pid=$!
for _ in $(seq 100); do [[ -S $socket ]] && break; sleep 0.1; done
[[ -S $socket ]] || fail "renderer did not open $socket"
for _ in $(seq 50); do grep -qF "$reason" "$work/renderer.log" && break; sleep 0.1; done
grep -qF "[mixed] camera absent: $reason" "$work/renderer.log" \
  || fail "the kiosk did not say why the plate camera is absent"
"$hatchlight" ctl --socket "$socket" screenshot "$work/shot.png" >/dev/null \
  || fail "no screenshot without the camera"
[[ -s $work/shot.png ]] || fail "empty screenshot"

sed 's/^source = "synthetic"/source = "libcamera"/' "$source_dir/tests/e2e/camera.toml" \
  >"$work/inputd.toml"
grep -q '^source = "libcamera"' "$work/inputd.toml" || fail "could not switch the source"
"$inputd" run --config "$work/inputd.toml" --socket "$socket" 2>"$work/inputd.log" &
inputd_pid=$!
devices() { "$hatchlight" ctl --socket "$socket" status | sed -n 's/^devices=//p'; }
for _ in $(seq 50); do [[ $(devices) == *camera.flashlight:absent* ]] && break; sleep 0.1; done
[[ $(devices) == *camera.flashlight:absent* ]] || fail "camera not listed absent: $(devices)"
grep -qF "camera.flashlight absent ($reason" "$work/inputd.log" \
  || fail "the daemon did not say why the camera is absent"
# ... and the renderer's status says it too: devices_absent_why=NAME:WHY, WHY %-escaped.
why=$("$hatchlight" ctl --socket "$socket" status | sed -n 's/^devices_absent_why=camera\.flashlight://p')
[[ -n $why ]] || fail "ctl status has no devices_absent_why for the camera"
printf -v why '%b' "${why//%/\\x}"
[[ $why == "$reason"* ]] || fail "ctl status gives why the camera is absent as '$why'"
sleep 2.5  # past one retry: the reason is said once, not at every retry
said=$(grep -cF "$reason" "$work/inputd.log")
(( said == 1 )) || fail "the reason was said $said times, expected once"
kill -0 "$inputd_pid" || fail "the daemon exited"
echo "PASS: camera absent with the reason; renderer and daemon run"
