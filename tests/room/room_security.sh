#!/bin/bash
# A room behind the broker's minimal secure setup (the one deploy/README.md shows): a TLS
# listener only, no anonymous clients, a password file and an ACL in which kiosks may read the
# control topic and write only their own status, and only the daemon may write control.
#   - a kiosk and the daemon with their own credentials over TLS: the kiosk follows the daemon;
#   - no password appears in any log;
#   - a password file that others can read: the kiosk refuses to start and says why;
#   - a wrong password: the broker refuses, the kiosk logs it, keeps retrying and keeps serving
#     its local socket;
#   - `ctl room` over TLS with credentials lists the kiosk.
#   - the ACL: a kiosk's credentials cannot change the room's control;
# usage: room_security.sh HATCHLIGHT INPUTD PUBLISH_RAW SOURCE_DIR
set -euo pipefail
hatchlight=$1 inputd=$2 publish_raw=$3 source_dir=$4
mosquitto=$(command -v mosquitto || true)
[[ -z $mosquitto && -x /usr/sbin/mosquitto ]] && mosquitto=/usr/sbin/mosquitto
mosquitto_passwd=$(command -v mosquitto_passwd || true)
if [[ -z $mosquitto || -z $mosquitto_passwd ]] || ! command -v openssl >/dev/null; then
  echo "SKIP: needs mosquitto, mosquitto_passwd (package mosquitto) and openssl"
  exit 77
fi

work=$(mktemp -d)
broker_pid="" kiosk_pid="" port=""
cleanup() {
  for pid in $kiosk_pid $broker_pid; do kill -KILL "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for log in "$work"/*.log; do echo "--- $log" >&2; tail -n 15 "$log" >&2; done
  exit 1
}
wait_until() {
  local seconds=$1 what=$2; shift 2
  for _ in $(seq $((seconds * 10))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.1; done
  fail "$what (waited ${seconds} s)"
}
port_open() { (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; }
prefix=test/hatchlight exhibit=gallery

# A throw-away CA and a server certificate for 127.0.0.1.
openssl req -x509 -newkey rsa:2048 -nodes -keyout "$work/ca.key" -out "$work/ca.crt" -days 2 \
  -subj "/CN=hatchlight test CA" 2>/dev/null
openssl req -newkey rsa:2048 -nodes -keyout "$work/server.key" -out "$work/server.csr" \
  -subj "/CN=127.0.0.1" 2>/dev/null
printf 'subjectAltName=IP:127.0.0.1\n' >"$work/san.ext"
openssl x509 -req -in "$work/server.csr" -CA "$work/ca.crt" -CAkey "$work/ca.key" -CAcreateserial \
  -out "$work/server.crt" -days 2 -extfile "$work/san.ext" 2>/dev/null

kiosk_password=kiosk-$RANDOM$RANDOM dial_password=dial-$RANDOM$RANDOM
touch "$work/passwd" && chmod 0600 "$work/passwd"
"$mosquitto_passwd" -b "$work/passwd" k1 "$kiosk_password"
"$mosquitto_passwd" -b "$work/passwd" dial "$dial_password"
# The ACL of deploy/README.md, section 9.
cat >"$work/acl" <<EOF
user dial
topic write $prefix/$exhibit/control

pattern read $prefix/$exhibit/control
pattern read $prefix/$exhibit/status/#
pattern write $prefix/$exhibit/status/%u
EOF
for _ in $(seq 20); do
  port=$((20000 + RANDOM % 40000))
  port_open && continue
  cat >"$work/mosquitto.conf" <<EOF
user $(id -un)
per_listener_settings false
allow_anonymous false
password_file $work/passwd
acl_file $work/acl
listener $port 127.0.0.1
cafile $work/ca.crt
certfile $work/server.crt
keyfile $work/server.key
EOF
  "$mosquitto" -c "$work/mosquitto.conf" >>"$work/broker.log" 2>&1 &
  broker_pid=$!
  for _ in $(seq 50); do port_open && break; kill -0 "$broker_pid" 2>/dev/null || break; sleep 0.1; done
  port_open && break
  port=""
done
[[ -n $port ]] || fail "no private mosquitto could listen on a loopback port"

printf '%s\n' "$kiosk_password" >"$work/k1.password" && chmod 0600 "$work/k1.password"
printf '%s\n' "$dial_password" >"$work/dial.password" && chmod 0600 "$work/dial.password"
mqtt_table() {  # mqtt_table NAME_FIELD NAME USER PASSWORD_FILE
  cat <<EOF
[mqtt]
enabled = true
host = "127.0.0.1"
port = $port
ca_file = "$work/ca.crt"
prefix = "$prefix"
exhibit = "$exhibit"
$1 = "$2"
username = "$3"
password_file = "$4"
reconnect_max_s = 1
EOF
}
mqtt_table kiosk k1 k1 "$work/k1.password" >"$work/k1.toml"
printf 'status_interval_s = 0.5\n' >>"$work/k1.toml"
ctl() { "$hatchlight" ctl --socket "$work/k1.sock" "$@"; }
room_state() { [[ $(ctl status | sed -n 's/^room=//p') == "$1" ]]; }
start_kiosk() {
  "$hatchlight" run --config "$1" --platform surfaceless --width 160 --height 90 \
    --socket "$work/k1.sock" >"$work/k1.out" 2>>"$work/k1.log" &
  kiosk_pid=$!
  wait_until 30 "the kiosk did not answer on its socket" ctl status
}

# ---- TLS with credentials ------------------------------------------------------------------
start_kiosk "$work/k1.toml"
wait_until 20 "the kiosk did not connect over TLS with its password" room_state connected
# The shipped mapping without its (disabled) [mqtt] table, the last in the file.
sed '/^\[mqtt\]/,$d' "$source_dir/config/inputd.toml" >"$work/inputd.toml"
mqtt_table origin dial dial "$work/dial.password" >>"$work/inputd.toml"
printf '0.000 knob0 +1\n0.100 knob0 +1\n' >"$work/two.timeline"
timeout 30 "$inputd" run --config "$work/inputd.toml" --sim "$work/two.timeline" --no-socket \
  2>"$work/inputd.log" || fail "the daemon could not publish over TLS with its password"
shows() { [[ $(ctl get light.azimuth) == light.azimuth=39 ]]; }
wait_until 20 "the kiosk does not follow the daemon over TLS" shows
echo "TLS + passwords + ACL: the kiosk follows the daemon (light.azimuth=39)"
"$hatchlight" ctl room --broker "127.0.0.1:$port" --ca-file "$work/ca.crt" --username k1 \
  --password-file "$work/k1.password" --prefix "$prefix" --wait-ms 1500 "$exhibit" 2>"$work/ctl.log" | tee "$work/room.txt"
grep -q '^k1  *online' "$work/room.txt" || fail "ctl room over TLS does not list k1 online"

# ---- the ACL: kiosks only read control ------------------------------------------------------
printf 'origin=k1 session=0000000000000001 hatchlight/1 1 0 set light.azimuth=200' >"$work/sneaky.payload"
"$publish_raw" 127.0.0.1 "$port" "$prefix/$exhibit/control" "$work/sneaky.payload" "$work/ca.crt" k1 \
  "$work/k1.password" 2>>"$work/publish.log" || true
printf 'origin=dial session=0000000000000002 hatchlight/1 1 0 set light.elevation=33' >"$work/dial.payload"
"$publish_raw" 127.0.0.1 "$port" "$prefix/$exhibit/control" "$work/dial.payload" "$work/ca.crt" dial \
  "$work/dial.password" 2>>"$work/publish.log" || fail "the dial's credentials could not publish control"
dial_applied() { [[ $(ctl get light.elevation) == light.elevation=33 ]]; }
wait_until 20 "the dial's update did not arrive" dial_applied
# One publisher after the other, one topic: had the kiosk's been let through, it came first.
[[ $(ctl get light.azimuth) == light.azimuth=39 ]] || fail "a kiosk's credentials changed the room: $(ctl get light.azimuth)"
echo "ACL: control published with a kiosk's credentials was dropped by the broker; the dial's arrived"

# ---- a password file others can read ------------------------------------------------------
chmod 0644 "$work/k1.password"
if "$hatchlight" run --config "$work/k1.toml" --platform surfaceless --width 160 --height 90 \
     --socket "$work/other.sock" >/dev/null 2>"$work/mode.log"; then
  fail "a kiosk started with a world-readable password file"
fi
grep -q "k1.toml:[0-9]*: mqtt.password_file: $work/k1.password: mode 0644 lets other users read the MQTT password" \
  "$work/mode.log" || fail "the refusal does not name the file and its mode: $(cat "$work/mode.log")"
echo "world-readable password file: $(grep -o 'mqtt.password_file: .*' "$work/mode.log")"
chmod 0600 "$work/k1.password"

# ---- a wrong password -----------------------------------------------------------------------
kill -TERM "$kiosk_pid"; wait "$kiosk_pid" 2>/dev/null || true
printf 'wrong-%s\n' "$RANDOM" >"$work/wrong.password" && chmod 0600 "$work/wrong.password"
sed "s|$work/k1.password|$work/wrong.password|" "$work/k1.toml" >"$work/wrong.toml"
rm -f "$work/k1.sock"
start_kiosk "$work/wrong.toml"
refused() { grep -q "refused the connection: .*not authori[sz]ed" "$work/k1.log"; }
wait_until 20 "a wrong password was not reported as refused" refused
ctl set light.elevation=20 >/dev/null || fail "local control does not work while the broker refuses us"
room_state connected && fail "connected with a wrong password"
echo "wrong password: $(grep -o 'mqtt: broker .* refused the connection: .*' "$work/k1.log" | head -n 1); local control works"

# ---- credentials never logged -------------------------------------------------------------
for secret in "$kiosk_password" "$dial_password" "$(head -n 1 "$work/wrong.password")"; do
  if grep -lF -- "$secret" "$work"/*.log "$work"/*.out 2>/dev/null; then fail "a password appears in a log"; fi
done
echo PASS
