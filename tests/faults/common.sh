# Shared by the fault scripts: a scratch dir, a renderer on a private socket, ctl, cleanup.
# Expects $hatchlight and $inputd to be set by the sourcing script.
work=$(mktemp -d)
socket=$work/control.sock
renderer_pid="" inputd_pid=""
cleanup() {
  [[ -n $inputd_pid ]] && kill -KILL "$inputd_pid" 2>/dev/null || true
  [[ -n $renderer_pid ]] && kill -KILL "$renderer_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for log in "$work"/*.log; do echo "--- $log" >&2; tail -n 20 "$log" >&2; done
  exit 1
}
ctl() { "$hatchlight" ctl --socket "$socket" "$@"; }
# start_renderer LOGNAME [ARGS...]: starts `hatchlight run [ARGS...]` in the background, waits
# for its socket.
start_renderer() {
  "$hatchlight" run --platform surfaceless --width 160 --height 90 --socket "$socket" "${@:2}" \
    >"$work/$1.out" 2>"$work/$1.log" &
  renderer_pid=$!
  for _ in $(seq 300); do ctl status >/dev/null 2>&1 && return 0; sleep 0.1; done
  fail "renderer did not answer on $socket"
}
# timeline FILE INPUT EVENT COUNT INTERVAL_S: COUNT events, one every INTERVAL_S seconds.
timeline() {
  awk -v input="$2" -v event="$3" -v n="$4" -v dt="$5" \
    'BEGIN { for (i = 0; i < n; ++i) printf "%.3f %s %s\n", i * dt, input, event }' >"$1"
}
# field KEY TEXT: the value of KEY= in TEXT (a `ctl status` reply).
field() { sed -n "s/^$1=//p" <<<"$2"; }
# kiosk_settings [TOML]: $work/hatchlight.toml, atomically replaced: a 160×90 surfaceless screen
# on $socket, then TOML (more tables, e.g. "[exhibit]\nscene = ...", as printf reads it).
kiosk_settings() {
  printf '[display]\nplatform = "surfaceless"\nwidth_px = 160\nheight_px = 90\n' \
    >"$work/hatchlight.toml.new"
  printf '[control]\nsocket = "%s"\n' "$socket" >>"$work/hatchlight.toml.new"
  printf "${1:-}" >>"$work/hatchlight.toml.new"
  mv "$work/hatchlight.toml.new" "$work/hatchlight.toml"
}
