#!/bin/bash
# What a technician reads off a kiosk: both programs' --version (the project version, the
# checkout's git description, the features built in, the same for both), and the renderer's
# status — version, GL renderer and driver (spaces as `_`, as reply tokens carry them), uptime —
# as lines and as one JSON object.
# usage: version_status.sh HATCHLIGHT INPUTD SOURCE_DIR PROJECT_VERSION
set -euo pipefail
hatchlight=$1 inputd=$2 source_dir=$3 project_version=$4
source "$(dirname "$0")/../faults/common.sh"

renderer_version=$("$hatchlight" --version)
inputd_version=$("$inputd" --version)
echo "$renderer_version"
echo "$inputd_version"
first_line=$(head -1 <<<"$renderer_version")
[[ $first_line == "hatchlight $project_version"* ]] \
  || fail "hatchlight --version: expected 'hatchlight $project_version...', got '$first_line'"
[[ $(head -1 <<<"$inputd_version") == "hatchlight-inputd ${first_line#hatchlight }" ]] \
  || fail "the two programs name different builds"
features=$(sed -n 's/^features: //p' <<<"$renderer_version")
[[ -n $features ]] || fail "hatchlight --version names no features line"
[[ $(sed -n 's/^features: //p' <<<"$inputd_version") == "$features" ]] \
  || fail "the two programs list different features"
# Built from a checkout: the description is git's, naming a commit of this repository (maybe an
# older one than HEAD: the tree may have moved on since the build).
if git -C "$source_dir" rev-parse --git-dir >/dev/null 2>&1; then
  described=$(sed -n 's/^hatchlight [^ ]* (git \(.*\))$/\1/p' <<<"$first_line")
  [[ -n $described ]] || fail "built from a checkout, but no git description in '$first_line'"
  commit=${described%-dirty}
  [[ $commit == *-g* ]] && commit=${commit##*-g}  # TAG-N-gHASH
  git -C "$source_dir" cat-file -e "$commit^{commit}" 2>/dev/null \
    || fail "'$described' names no commit of $source_dir"
fi

start_renderer renderer
status=$(ctl status)
field() { sed -n "s/^$1=//p" <<<"$status"; }
version=$(field version)
[[ $version == "$project_version"* ]] || fail "status version=$version, expected $project_version..."
[[ -n $(field gl_renderer) && $(field gl_renderer) != "?" ]] || fail "status names no gl_renderer"
[[ $(field gl_version) == *"OpenGL_ES"* ]] || fail "status gl_version=$(field gl_version)"
[[ -n $(field uptime_s) ]] || fail "status has no uptime_s"

ctl status --json >"$work/status.json"
python3 - "$work/status.json" "$version" <<'PY' || fail "ctl status --json: $(cat "$work/status.json")"
import json, sys
status = json.load(open(sys.argv[1]))
assert isinstance(status, dict), "not one object"
assert status["version"] == sys.argv[2], status["version"]
assert isinstance(status["frames"], int) and isinstance(status["uptime_s"], float), status
assert isinstance(status["technique"], str), status
PY
echo "PASS: version $version; status as lines and JSON"
