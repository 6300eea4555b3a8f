#!/bin/bash
# The bash completion (deploy/bash-completion/hatchlight) completes subcommands, options,
# control keys and their values by asking the programs: sourced here, called as bash calls
# it (COMP_WORDS, COMP_CWORD), its COMPREPLY checked.
# usage: completion_test.sh COMPLETION_FILE [DIR...]    (DIR...: where hatchlight and
#        hatchlight-inputd are, put first on PATH; default: the PATH as it is)
set -uo pipefail
completion=$1; shift
for dir in "$@"; do PATH="$dir:$PATH"; done
# shellcheck source=deploy/bash-completion/hatchlight
source "$completion" || { echo "FAILED: cannot source $completion"; exit 1; }
failures=0

# expect "WORDS..." WORD...: completing the last of WORDS offers every WORD.
# expect_only "WORDS..." WORD...: offers exactly WORD... (in any order).
complete_words() {
  read -r -a COMP_WORDS <<<"$1"
  [[ $1 == *" " ]] && COMP_WORDS+=("")
  COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))
  COMPREPLY=()
  _hatchlight
}
expect() {
  local words=$1 want missing=(); shift
  complete_words "$words"
  for want in "$@"; do
    printf '%s\n' "${COMPREPLY[@]}" | grep -qxF -- "$want" || missing+=("$want")
  done
  if (( ${#missing[@]} == 0 )); then echo "ok: '$words' offers $*"
  else echo "FAILED: '$words' offers (${COMPREPLY[*]}), not ${missing[*]}"; failures=$((failures + 1)); fi
}
expect_only() {
  local words=$1; shift
  complete_words "$words"
  if [[ $(printf '%s\n' "${COMPREPLY[@]}" | sort) == "$(printf '%s\n' "$@" | sort)" ]]; then
    echo "ok: '$words' offers only $*"
  else echo "FAILED: '$words' offers (${COMPREPLY[*]}), expected only $*"; failures=$((failures + 1)); fi
}

for program in hatchlight hatchlight-inputd; do
  command -v "$program" >/dev/null || { echo "FAILED: $program is not on PATH"; exit 1; }
done
expect "hatchlight " run render reference export bench ctl
expect_only "hatchlight re" render reference
expect "hatchlight ctl " set get status screenshot keys room
expect "hatchlight --socket /tmp/s ctl " set get
expect_only "hatchlight ctl set light.az" light.azimuth=
expect "hatchlight ctl set technique = " pcf map pcss area auto
expect_only "hatchlight ctl set technique = pc" pcf pcss
expect_only "hatchlight ctl set style=c" style=copper
expect_only "hatchlight ctl set outline.enabled = " true false
expect_only "hatchlight ctl get pcss.b" pcss.blocker_samples
expect "hatchlight render --sc" --scene
expect "hatchlight render --scene default --wi" --width
expect_only "hatchlight render --set light.el" light.elevation=
expect "hatchlight-inputd " run decode-hid replay-gpio
expect "hatchlight-inputd run --" --config --sim --socket
expect_only "hatchlight-inputd --vers" --version

if (( failures > 0 )); then echo "FAILED: $failures completion(s)"; exit 1; fi
echo "passed"
