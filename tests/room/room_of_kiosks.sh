#!/bin/bash
# A room of kiosks through a real, private Mosquitto broker (loopback, a free port, a config of
# its own in a temp dir): three headless renderers follow one input daemon that plays a sim
# timeline and publishes to <prefix>/<exhibit>/control.
#   1. all three apply the same updates and end in the daemon's state; the spread between them
#      of the time each applied the same update is reported (not asserted: no timing asserts);
#   2. the broker is killed mid-run and restarted: every kiosk keeps its state and answers its
#      local socket meanwhile, all reconnect without a restart, the daemon's updates resume;
#   3. a local change on one kiosk survives the broker handing out its retained (older) copy again;
#   4. a kiosk killed is marked offline by its last will; restarted, it shows the retained state;
#   5. garbage, oversized, out-of-range and wrong-command payloads are rejected and logged with
#      the field, every kiosk keeps its state; `ctl room` lists the kiosks throughout;
#   6. `ctl room set` (a technician's laptop) changes the scene and controls of every kiosk;
#      what a kiosk would refuse is refused before publishing; `ctl room --kiosk` filters.
# usage: room_of_kiosks.sh HATCHLIGHT INPUTD PUBLISH_RAW SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 publish_raw=$3 source_dir=$4
mosquitto=$(command -v mosquitto || true)
[[ -z $mosquitto && -x /usr/sbin/mosquitto ]] && mosquitto=/usr/sbin/mosquitto
if [[ -z $mosquitto ]]; then
  echo "SKIP: no mosquitto broker binary (Debian package mosquitto; deploy/bootstrap.sh installs it)"
  exit 77
fi

work=$(mktemp -d)
kiosks=(k1 k2 k3)
declare -A kiosk_pid=()
broker_pid="" inputd_pid="" port=""
prefix=test/hatchlight exhibit=gallery
control_topic=$prefix/$exhibit/control
cleanup() {
  for pid in $inputd_pid $broker_pid "${kiosk_pid[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for log in "$work"/*.log; do echo "--- $log" >&2; grep -v 'debug mqtt: applied\|debug control' "$log" | tail -n 15 >&2; done
  exit 1
}
ctl() { local kiosk=$1; shift; "$hatchlight" ctl --socket "$work/$kiosk.sock" "$@"; }
room() { "$hatchlight" ctl room --broker "127.0.0.1:$port" --prefix "$prefix" --wait-ms 500 "$exhibit" 2>/dev/null; }
# wait_until SECONDS WHAT COMMAND...: polls COMMAND every 0.1 s.
wait_until() {
  local seconds=$1 what=$2; shift 2
  for _ in $(seq $((seconds * 10))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.1; done
  fail "$what (waited ${seconds} s)"
}
port_open() { (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; }

start_broker() {
  # `user`: started as root, mosquitto would otherwise drop to user mosquitto, which cannot
  # write its database into our temp dir.
  cat >"$work/mosquitto.conf" <<EOF
listener $port 127.0.0.1
allow_anonymous true
user $(id -un)
persistence true
persistence_location $work/
EOF
  "$mosquitto" -c "$work/mosquitto.conf" >>"$work/broker.log" 2>&1 &
  broker_pid=$!
  for _ in $(seq 50); do
    port_open && return 0
    kill -0 "$broker_pid" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}
for _ in $(seq 20); do
  port=$((20000 + RANDOM % 40000))
  port_open && continue
  start_broker && break
  port=""
done
[[ -n $port ]] || fail "no private mosquitto could listen on a loopback port"
echo "broker: $mosquitto on 127.0.0.1:$port"

kiosk_state() { ctl "$1" get light.azimuth light.elevation technique | tr '\n' ' '; }
room_state() { [[ $(ctl "$1" status | sed -n 's/^room=//p') == "$2" ]]; }
start_kiosk() {
  cat >"$work/$1.toml" <<EOF
[mqtt]
enabled = true
host = "127.0.0.1"
port = $port
prefix = "$prefix"
exhibit = "$exhibit"
kiosk = "$1"
status_interval_s = 0.5
reconnect_max_s = 1
EOF
  SPDLOG_LEVEL=debug "$hatchlight" run --config "$work/$1.toml" --platform surfaceless --width 160 \
    --height 90 --socket "$work/$1.sock" >"$work/$1.out" 2>>"$work/$1.log" &
  kiosk_pid[$1]=$!
  wait_until 30 "kiosk $1 did not answer on its socket" ctl "$1" status
  wait_until 20 "kiosk $1 did not connect to the broker" room_state "$1" connected
}
for kiosk in "${kiosks[@]}"; do start_kiosk "$kiosk"; done

# The shipped mapping without its (disabled) [mqtt] table, the last in the file.
sed '/^\[mqtt\]/,$d' "$source_dir/config/inputd.toml" >"$work/inputd.toml"
cat >>"$work/inputd.toml" <<EOF

[mqtt]
enabled = true
host = "127.0.0.1"
port = $port
prefix = "$prefix"
exhibit = "$exhibit"
origin = "dial"
reconnect_max_s = 1
EOF
all_show() {  # all_show STATE: every kiosk shows exactly STATE (see kiosk_state)
  for kiosk in "${kiosks[@]}"; do [[ $(kiosk_state "$kiosk") == "$1" ]] || return 1; done
}

# ---- 1. one daemon, three kiosks ------------------------------------------------------------
# knob0 +1 every 50 ms (60 detents of 2 deg: 35 -> 155), button0 once (pcf -> map).
awk 'BEGIN { for (i = 0; i < 60; ++i) { printf "%.3f knob0 +1\n", i * 0.05; if (i == 30) printf "%.3f button0 press\n%.3f button0 release\n", i * 0.05, i * 0.05 } }' \
  >"$work/phase1.timeline"
timeout 60 "$inputd" run --config "$work/inputd.toml" --sim "$work/phase1.timeline" --no-socket \
  2>"$work/inputd1.log" || fail "the daemon did not finish publishing its timeline"
expected="light.azimuth=155 light.elevation=60 technique=map "
wait_until 20 "not every kiosk shows '$expected'" all_show "$expected"
echo "1. all kiosks: $expected"
applied_seqs() { sed -n 's/.*mqtt: applied origin=dial seq=\([0-9]*\) retained=0 .*/\1/p' "$work/$1.log" | sort -n | tr '\n' ' '; }
seqs_k1=$(applied_seqs k1)
[[ -n $seqs_k1 ]] || fail "k1 logged no applied updates"
for kiosk in "${kiosks[@]}"; do
  [[ $(applied_seqs "$kiosk") == "$seqs_k1" ]] || fail "$kiosk applied other updates than k1: $(applied_seqs "$kiosk") vs $seqs_k1"
done
last_seq=$(tr ' ' '\n' <<<"$seqs_k1" | sed '/^$/d' | tail -n 1)
frame_ms=$(ctl k1 status | sed -n 's/^frame_ms_median=//p')
# Per update applied by all three: the latest minus the earliest apply time, sorted.
cat "$work"/k[123].log | sed -n 's/.*mqtt: applied origin=dial seq=\([0-9]*\) retained=0 .* at_ns=\([0-9]*\)/\1 \2/p' |
  awk '{ n[$1]++; if (!($1 in lo) || $2 < lo[$1]) lo[$1] = $2; if (!($1 in hi) || $2 > hi[$1]) hi[$1] = $2 }
       END { for (s in n) if (n[s] == 3) printf "%.3f\n", (hi[s] - lo[s]) / 1e6 }' | sort -n >"$work/spread_ms.txt"
awk -v frame_ms="$frame_ms" -v seqs="$(wc -w <<<"$seqs_k1")" -v last="$last_seq" '
  { spread[NR] = $1 }
  END {
    p50 = spread[int((NR - 1) * 0.50) + 1]; p99 = spread[int((NR - 1) * 0.99) + 1]
    printf "   %d updates applied by all three (seq 1..%d; the others coalesced while one was in flight)\n", seqs, last
    printf "   apply-time spread between the kiosks: p50 %.2f ms, p99 %.2f ms, max %.2f ms over %d updates\n", p50, p99, spread[NR], NR
    printf "   (one 60 Hz frame: 16.7 ms; median frame time of k1 here: %s ms)\n", frame_ms
  }' "$work/spread_ms.txt"
room | tee "$work/room1.txt"
for kiosk in "${kiosks[@]}"; do grep -q "^$kiosk  *online " "$work/room1.txt" || fail "ctl room does not list $kiosk online"; done
# The same from a kiosk's own settings file (broker, prefix and exhibit from its [mqtt]).
"$hatchlight" ctl room --config "$work/k2.toml" --wait-ms 500 >"$work/room1-config.txt" 2>"$work/ctl.log" \
  || fail "ctl room --config failed: $(cat "$work/ctl.log")"
[[ $(grep -c '  online ' "$work/room1-config.txt") == 3 ]] || fail "ctl room --config does not list three kiosks online"

# ---- 2. the broker dies mid-run and comes back ---------------------------------------------
# knob0 +1 every 100 ms (50 detents: 35 -> 135), knob1 -1 four times (60 -> 40).
awk 'BEGIN { for (i = 0; i < 50; ++i) { printf "%.3f knob0 +1\n", i * 0.1; if (i % 5 == 0 && i <= 15) printf "%.3f knob1 -1\n", i * 0.1 } }' \
  >"$work/phase2.timeline"
"$inputd" run --config "$work/inputd.toml" --sim "$work/phase2.timeline" --no-socket 2>"$work/inputd2.log" &
inputd_pid=$!
sleep 1.5
kill -KILL "$broker_pid"; wait "$broker_pid" 2>/dev/null || true
wait_until 20 "k1 did not notice the broker is gone" room_state k1 retrying
declare -A during=()
for kiosk in "${kiosks[@]}"; do during[$kiosk]=$(kiosk_state "$kiosk") || fail "$kiosk stopped answering without a broker"; done
ctl k2 set style=copper >/dev/null || fail "k2's local control does not work without a broker"
sleep 1
for kiosk in "${kiosks[@]}"; do
  [[ $(kiosk_state "$kiosk") == "${during[$kiosk]}" ]] || fail "$kiosk changed state with no broker"
done
echo "2. broker killed: kiosks keep '${during[k1]}', k2 took a local set"
start_broker || fail "the broker did not come back on port $port"
for kiosk in "${kiosks[@]}"; do wait_until 20 "$kiosk did not reconnect" room_state "$kiosk" connected; done
wait "$inputd_pid" || fail "the daemon did not finish after the broker came back"
inputd_pid=""
expected="light.azimuth=135 light.elevation=40 technique=pcf "
wait_until 20 "not every kiosk shows '$expected' after the broker restart" all_show "$expected"
[[ $(ctl k2 get style) == style=copper ]] || fail "k2 lost its local style (the daemon never set it)"
for kiosk in "${kiosks[@]}"; do grep -q "mqtt: reconnected" "$work/$kiosk.log" || fail "$kiosk did not log its reconnect"; done
echo "   broker back: all reconnected without a restart, all show '$expected'"

# ---- 3. an old retained message never overrides a newer local change ------------------------
ctl k1 set light.azimuth=111 >/dev/null
dropped() { grep -c "already applied; dropped" "$work/$1.log" || true; }
declare -A dropped_before=()
for kiosk in "${kiosks[@]}"; do dropped_before[$kiosk]=$(dropped "$kiosk"); done
kill -TERM "$broker_pid"; wait "$broker_pid" 2>/dev/null || true   # clean stop: the retained copy is saved
start_broker || fail "the broker did not restart"
redelivered() { (( $(dropped "$1") > dropped_before[$1] )); }
for kiosk in "${kiosks[@]}"; do wait_until 20 "$kiosk was not handed the retained copy again" redelivered "$kiosk"; done
[[ $(ctl k1 get light.azimuth) == light.azimuth=111 ]] || fail "the retained copy overrode k1's local change: $(ctl k1 get light.azimuth)"
[[ $(kiosk_state k2) == "$expected" ]] || fail "k2 changed on a redelivered retained copy"
echo "3. retained copy redelivered to all and dropped as already applied; k1 keeps its local azimuth 111"

# ---- 4. a kiosk dies and comes back ----------------------------------------------------------
kill -KILL "${kiosk_pid[k3]}"; wait "${kiosk_pid[k3]}" 2>/dev/null || true
k3_offline() { room | grep -q '^k3  *offline'; }
wait_until 20 "the broker did not mark k3 offline (last will)" k3_offline
echo "4. k3 killed: ctl room shows it offline"
rm -f "$work/k3.sock"
start_kiosk k3
shows() { [[ $(kiosk_state "$1") == "$2" ]]; }
wait_until 20 "restarted k3 does not show the retained state '$expected'" shows k3 "$expected"
grep -q "mqtt: applied origin=dial seq=[0-9]* retained=1" "$work/k3.log" || fail "k3 did not take the retained copy"
k3_online() { room | grep -q '^k3  *online'; }
wait_until 20 "ctl room does not list the restarted k3 online" k3_online
echo "   restarted: k3 shows the retained '$expected' and is online again"

# ---- 5. bad payloads ------------------------------------------------------------------------
header="origin=evil session=0000000000000001"
printf '\x00\x01garbage\xff\xfe' >"$work/garbage.payload"
head -c 20000 /dev/zero | tr '\0' x >"$work/oversized.payload"
printf '%s hatchlight/1 1 0 set light.elevation=500' "$header" >"$work/out_of_range.payload"
printf '%s hatchlight/1 2 0 get light.azimuth' "$header" >"$work/wrong_command.payload"
printf '%s hatchlight/1 3 0 set light.colour=red' "$header" >"$work/unknown_key.payload"
printf 'hatchlight/1 4 0 set light.azimuth=10' >"$work/no_origin.payload"
declare -A before=()
for kiosk in "${kiosks[@]}"; do before[$kiosk]=$(kiosk_state "$kiosk"); done
rejections() { grep -c "mqtt: $control_topic: rejected:" "$work/$1.log" || true; }
count=0
for bad in garbage:payload oversized:payload out_of_range:light.elevation wrong_command:command \
           unknown_key:light.colour no_origin:origin; do
  name=${bad%%:*} field=${bad#*:}
  "$publish_raw" 127.0.0.1 "$port" "$control_topic" "$work/$name.payload" || fail "could not publish $name"
  count=$((count + 1))
  for kiosk in "${kiosks[@]}"; do
    rejected_all() { (( $(rejections "$1") >= count )); }
    wait_until 20 "$kiosk did not reject the $name payload" rejected_all "$kiosk"
    grep "rejected:" "$work/$kiosk.log" | tail -n 1 | grep -q "rejected: $field: .*; state unchanged" \
      || fail "$kiosk rejected $name without naming $field: $(grep 'rejected:' "$work/$kiosk.log" | tail -n 1)"
    kill -0 "${kiosk_pid[$kiosk]}" 2>/dev/null || fail "$kiosk died on the $name payload"
  done
  echo "5. $name payload: rejected by all, field $field: $(grep 'rejected:' "$work/k1.log" | tail -n 1 | sed 's/^error //')"
done
for kiosk in "${kiosks[@]}"; do
  [[ $(kiosk_state "$kiosk") == "${before[$kiosk]}" ]] || fail "$kiosk changed state on a bad payload"
done
all_report_rejections() { room | awk -v n="$count" 'NR > 1 && $2 == "online" && $9 == n { ok++ } END { exit ok == 3 ? 0 : 1 }'; }
wait_until 20 "ctl room does not show rejected=$count for every kiosk" all_report_rejections
room

# ---- 6. a technician's `ctl room set` from a laptop ------------------------------------------
room_set() { "$hatchlight" ctl room --broker "127.0.0.1:$port" --prefix "$prefix" set "$@"; }
from_ctl() { grep -c "mqtt: applied origin=ctl-" "$work/$1.log" || true; }
# Refused before anything is published: a bad value, a path for scene=, --kiosk with set.
for bad in "light.elevation=500:light.elevation: out of range" "scene=/etc/x.toml:scene: '/etc/x.toml' is a path" \
           "no.such.key=1:no.such.key: unknown key"; do
  pair=${bad%%:*} words=${bad#*:}
  if room_set "$pair" "$exhibit" 2>"$work/room_set.err"; then fail "ctl room set $pair was published"; fi
  grep -q "^hatchlight ctl room: $words" "$work/room_set.err" || fail "ctl room set $pair: $(cat "$work/room_set.err")"
done
"$hatchlight" ctl room --broker "127.0.0.1:$port" --prefix "$prefix" --kiosk k1 set technique=map "$exhibit" \
  2>"$work/room_set.err" && fail "ctl room set with --kiosk was accepted"
grep -q "^hatchlight ctl room: --kiosk: a set goes to the whole exhibit" "$work/room_set.err" \
  || fail "ctl room set --kiosk: $(cat "$work/room_set.err")"
room_set scene=look_gallery technique=volume light.azimuth=77 "$exhibit" >"$work/room_set.out" \
  || fail "ctl room set failed"
grep -q "^published to $control_topic: origin=ctl-.* set scene=look_gallery technique=volume light.azimuth=77$" \
  "$work/room_set.out" || fail "ctl room set said: $(cat "$work/room_set.out")"
shows_set() {
  [[ $(ctl "$1" get technique light.azimuth | tr '\n' ' ') == "technique=volume light.azimuth=77 " &&
     $(ctl "$1" status | sed -n 's/^scene=//p') == look_gallery ]]
}
for kiosk in "${kiosks[@]}"; do wait_until 30 "$kiosk does not show the technician's set" shows_set "$kiosk"; done
for kiosk in "${kiosks[@]}"; do
  [[ $(from_ctl "$kiosk") == 1 ]] || fail "$kiosk applied $(from_ctl "$kiosk") messages from ctl (the refused ones were published?)"
done
echo "6. ctl room set: all kiosks show scene look_gallery, technique volume, azimuth 77; bad values refused unpublished"
"$hatchlight" ctl room --broker "127.0.0.1:$port" --prefix "$prefix" --wait-ms 500 --kiosk k2 "$exhibit" \
  >"$work/room_k2.txt" || fail "ctl room --kiosk k2 failed"
[[ $(grep -c online "$work/room_k2.txt") == 1 ]] && grep -q "^k2  *online .* look_gallery " "$work/room_k2.txt" \
  || fail "ctl room --kiosk k2 listed: $(cat "$work/room_k2.txt")"
"$hatchlight" ctl room --broker "127.0.0.1:$port" --prefix "$prefix" --wait-ms 500 --kiosk k9 "$exhibit" \
  >/dev/null 2>"$work/room_k9.err" && fail "ctl room --kiosk k9 (no such kiosk) exited 0"
grep -q "no status from 'k9'" "$work/room_k9.err" || fail "ctl room --kiosk k9: $(cat "$work/room_k9.err")"

# A clean stop says offline at once (not only through the will).
kill -TERM "${kiosk_pid[k1]}"; wait "${kiosk_pid[k1]}" 2>/dev/null || true
k1_offline() { room | grep -q '^k1  *offline'; }
wait_until 20 "k1 stopped cleanly but is not offline" k1_offline
echo PASS
