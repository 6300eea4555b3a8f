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

# run_inputd LOG journal|terminal [VAR=value ...] [-- OPTION ...]: the input daemon for 1.5 s
# with stderr in LOG, which is the journal's stream for `journal`; the VARs in its environment,
# the OPTIONs before `run`.
run_inputd() {
  local log=$1 as=$2
  shift 2
  local environment=()
  while (( $# > 0 )) && [[ $1 != -- ]]; do environment+=("$1"); shift; done
  (( $# > 0 )) && shift
  : >"$log"
  [[ $as == journal ]] && environment+=("JOURNAL_STREAM=$(stat -c '%d:%i' "$log")")
  env -u JOURNAL_STREAM "${environment[@]}" "$inputd" "$@" run \
    --config "$source_dir/config/inputd.toml" --socket "$work/no-renderer.sock" 2>>"$log" &
  local pid=$!
  sleep 1.5
  kill -TERM "$pid"
  wait "$pid" || true
}

run_inputd "$work/default.log" journal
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

run_inputd "$work/debug.log" journal SPDLOG_LEVEL=debug
grep -q '^<7>' "$work/debug.log" || fail "SPDLOG_LEVEL=debug wrote no debug line"

# --log-level over SPDLOG_LEVEL: only warnings and worse.
run_inputd "$work/quiet.log" journal SPDLOG_LEVEL=debug -- --log-level warning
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
run_inputd "$work/terminal.log" terminal
grep -q '^\[[0-9-]* [0-9:.]*\] \[hatchlight-inputd\] \[warning\] inputd: .* absent' "$work/terminal.log" \
  || fail "terminal format changed: $(head -n1 "$work/terminal.log")"
grep -q '^<' "$work/terminal.log" && fail "priority prefix outside the journal"
echo "PASS"
