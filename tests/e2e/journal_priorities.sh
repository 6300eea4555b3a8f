#!/bin/bash
# Log lines as the journal receives them. With JOURNAL_STREAM naming stderr (what systemd sets
# for a unit whose stderr is the journal), every line starts with its syslog priority and has
# no timestamp of its own; --log-level and SPDLOG_LEVEL choose what is written; elsewhere the
# terminal format stays. The input daemon runs with the shipped config on a machine without
# its devices (each is absent: a warning) and no renderer; the renderer fails on a missing scene.
# usage: journal_priorities.sh HATCHLIGHT INPUTD SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Runs the input daemon for 1.5 s with stderr in $1 as the journal's stream; further arguments
# (VAR=value) go into its environment.
inputd_as_journal() {
  local log=$1; shift
  : >"$log"
  local stream
  stream=$(stat -c '%d:%i' "$log")
  env JOURNAL_STREAM="$stream" "$@" "$inputd" run --config "$source_dir/config/inputd.toml" \
    --socket "$work/no-renderer.sock" 2>>"$log" &
  local pid=$!
  sleep 1.5
  kill -TERM "$pid"
  wait "$pid" || true
}

inputd_as_journal "$work/default.log"
cat "$work/default.log"
grep -qv '^<[0-7]>' "$work/default.log" && fail "a line without a priority: $(grep -v '^<[0-7]>' "$work/default.log" | head -n1)"
grep -q '^<[0-7]>\[\?[0-9]\{4\}-' "$work/default.log" && fail "a line with its own timestamp"
grep -q '^<4>inputd: .* absent' "$work/default.log" || fail "no absent device at warning priority"
grep -q '^<6>inputd: ' "$work/default.log" || fail "no info line"
grep -q '^<7>' "$work/default.log" && fail "debug lines at the default level"
# Each absent device is explained at info, once: why its candidates were refused, or that none
# is there (this machine has no GPIO chip, HID controller or PowerMate).
for device in gpio.knob0 hid.dial evdev.powermate evdev.rotary; do
  n=$(grep -c "^<6>inputd: $device: " "$work/default.log" || true)
  (( n >= 1 )) || fail "$device's absence is not explained at info"
  (( n == $(grep "^<6>inputd: $device: " "$work/default.log" | sort -u | wc -l) )) \
    || fail "$device's reason repeated"
done
grep -q '^<6>inputd: gpio.knob0: gpio: cannot open chip' "$work/default.log" \
  || fail "the GPIO chip's absence is not the reason given"

inputd_as_journal "$work/debug.log" SPDLOG_LEVEL=debug
grep -q '^<7>' "$work/debug.log" || fail "SPDLOG_LEVEL=debug wrote no debug line"

# --log-level over SPDLOG_LEVEL: only warnings and worse.
: >"$work/quiet.log"
JOURNAL_STREAM=$(stat -c '%d:%i' "$work/quiet.log") SPDLOG_LEVEL=debug "$inputd" --log-level warning \
  run --config "$source_dir/config/inputd.toml" --socket "$work/no-renderer.sock" 2>>"$work/quiet.log" &
pid=$!; sleep 1.5; kill -TERM "$pid"; wait "$pid" || true
grep -q '^<4>' "$work/quiet.log" || fail "--log-level warning hid the warnings"
grep -q '^<[67]>' "$work/quiet.log" && fail "--log-level warning let through: $(grep '^<[67]>' "$work/quiet.log" | head -n1)"

# The renderer's error, as the journal sees it.
: >"$work/renderer.log"
if JOURNAL_STREAM=$(stat -c '%d:%i' "$work/renderer.log") "$hatchlight" render \
     --scene "$work/missing.toml" --out "$work/out" 2>>"$work/renderer.log"; then
  fail "render of a missing scene succeeded"
fi
cat "$work/renderer.log"
grep -q '^<3>.*missing.toml' "$work/renderer.log" || fail "the renderer's error is not at priority 3"

# Not the journal's stream (a terminal, a file of one's own): today's format, no priorities.
"$inputd" run --config "$source_dir/config/inputd.toml" --socket "$work/no-renderer.sock" \
  2>"$work/terminal.log" &
pid=$!; sleep 1.5; kill -TERM "$pid"; wait "$pid" || true
grep -q '^\[[0-9-]* [0-9:.]*\] \[hatchlight-inputd\] \[warning\] inputd: .* absent' "$work/terminal.log" \
  || fail "terminal format changed: $(head -n1 "$work/terminal.log")"
grep -q '^<' "$work/terminal.log" && fail "priority prefix outside the journal"
echo "PASS"
