#!/bin/bash
# Opening hours in a running kiosk, on a clock the test sets: the renderer's time zone is
# chosen so that local midnight comes a few seconds after it starts, and [schedule] opens at
# midnight. Closed: power=off, a set is kept but not drawn, screenshots are refused. At
# midnight the display wakes and shows the current state. `ctl set power=` overrides until the
# next scheduled change; asking for what the schedule gives ends the override.
# usage: opening_hours.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2
source "$(dirname "$0")/../faults/common.sh"

kiosk_settings '[schedule]\nweekdays = ["00:00-12:00"]\nweekend = ["00:00-12:00"]\n'
# start_closed OPENS_IN_S: a renderer whose local midnight is OPENS_IN_S away; true when it
# answered with at least 10 s of closed time left for the checks below (six ctl calls, each up
# to a second or more on a loaded machine).
start_closed() {
  local started=$(date +%s)
  # A POSIX zone whose local time is 24 h - OPENS_IN_S now: "HLT-HH:MM:SS" is that far east.
  local offset_s=$(( (86400 - $1 - started % 86400 + 86400) % 86400 ))
  local zone
  zone=$(printf 'HLT-%02d:%02d:%02d' $((offset_s / 3600)) $((offset_s % 3600 / 60)) $((offset_s % 60)))
  TZ=$zone "$hatchlight" run --config "$work/hatchlight.toml" >"$work/renderer.out" \
    2>"$work/renderer.log" &
  renderer_pid=$!
  for _ in $(seq 300); do ctl status >/dev/null 2>&1 && break; sleep 0.1; done
  opens_at=$((started + $1))
  (( $(date +%s) + 10 < opens_at ))
}
# A loaded machine starts slowly: then again, with midnight further off.
for opens_in_s in 16 30 60; do
  start_closed "$opens_in_s" && break
  kill -TERM "$renderer_pid"; wait "$renderer_pid" || true; renderer_pid=""
done
[[ -n $renderer_pid ]] || fail "the renderer never answered within 50 s"
status=$(ctl status) || fail "renderer did not answer"
[[ $(field power "$status") == off ]] \
  || fail "not closed before midnight: $(tr '\n' ' ' <<<"$status")"
[[ $(field power_source "$status") == schedule ]] || fail "power_source: $status"
[[ $(field power_next_change "$status") == *T00:00:00+* ]] || fail "next change: $status"
[[ $(ctl get power) == power=off ]] || fail "get power: $(ctl get power)"
frames=$(field frames "$status")
ctl set light.azimuth=90 >/dev/null
ctl screenshot "$work/closed.png" 2>"$work/screenshot.err" && fail "a screenshot while closed"
grep -q "power" "$work/screenshot.err" || fail "screenshot refusal: $(cat "$work/screenshot.err")"
sleep 0.2
status=$(ctl status)
[[ $(field power "$status") == off ]] || fail "midnight came before the checks of closed time"
[[ $(field frames "$status") == "$frames" ]] || fail "a frame was drawn while closed"

until [[ $(field power "$(ctl status)") == on ]]; do
  (( $(date +%s) < opens_at + 10 )) || fail "the display did not wake at midnight"
  sleep 0.1
done
ctl screenshot "$work/open.png" >/dev/null || fail "no screenshot after waking"
status=$(ctl status)
(( $(field frames "$status") > frames )) || fail "nothing drawn after waking: $status"
[[ $(ctl get light.azimuth) == light.azimuth=90 ]] || fail "the set made while closed was lost"
[[ $(field power_next_change "$status") == *T12:00:00+* ]] || fail "next change: $status"
grep -q "power: off (schedule" "$work/renderer.log" || fail "switching off not logged"
grep -q "power: on (schedule" "$work/renderer.log" || fail "waking not logged"

ctl set power=off >/dev/null
status=$(ctl status)
[[ $(field power "$status") == off && $(field power_source "$status") == override ]] \
  || fail "override off: $status"
# The override ends at 12:00 into closing time: the power next comes on at the next midnight.
[[ $(field power_next_change "$status") == *T00:00:00+* ]] || fail "next change: $status"
ctl set power=on >/dev/null
status=$(ctl status)
[[ $(field power "$status") == on && $(field power_source "$status") == schedule ]] \
  || fail "back to the schedule: $status"
echo "opening hours: closed, woke at midnight with the state set meanwhile, overridden and back"
