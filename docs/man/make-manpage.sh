#!/bin/bash
# Makes a program's man page with help2man: the NAME, options and usage from `PROGRAM --help`
# and `--version`, one subsection per subcommand (nested ones too) from `PROGRAM SUB... --help`,
# and the hand-written sections of INCLUDE (help2man's include format). The page must render
# without warnings (groff -ww); it is written gzip -9n, as Debian packages ship man pages.
#
# usage: make-manpage.sh PROGRAM SECTION INCLUDE OUT.gz [RUNNER...]
#   RUNNER: how to run PROGRAM where it can't run by itself (a cross build's
#   CMAKE_CROSSCOMPILING_EMULATOR, e.g. qemu-aarch64-static).
# SOURCE_DATE_EPOCH, when set, dates the page (help2man reads it).
set -euo pipefail
(( $# >= 4 )) || { echo "usage: $0 PROGRAM SECTION INCLUDE OUT.gz [RUNNER...]" >&2; exit 2; }
program=$1 section=$2 include=$3 out=$4
shift 4
runner=("$@")
name=$(basename "$program")

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# help2man runs the program by path: a wrapper that goes through RUNNER.
{
  echo '#!/bin/sh'
  printf 'exec'; printf ' %q' "${runner[@]}" "$program"; echo ' "$@"'
} >"$tmp/$name"
chmod +x "$tmp/$name"

# The subcommands listed in the SUBCOMMANDS: section of `PROGRAM WORDS... --help`.
subcommands() {
  "$tmp/$name" "$@" --help | awk '
    /^[A-Za-z ]*:$/ { listing = (toupper($0) == "SUBCOMMANDS:"); next }
    listing && /^  [^ ]/ { print $1 }
    /^$/ { listing = 0 }'
}

# roff for preformatted text: backslashes escaped, a leading . or ' made literal.
preformatted() {
  echo ".nf"
  sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"
  echo ".fi"
}

# One subsection per subcommand, depth first: "hatchlight ctl", "hatchlight ctl set", ...
describe() {
  local sub
  for sub in $(subcommands "$@"); do
    echo ".SS \"$name $* $sub\"" | sed 's/  */ /g'
    "$tmp/$name" "$@" "$sub" --help | preformatted
    describe "$@" "$sub"
  done
}

{
  echo "[COMMANDS]"
  printf '%s\n' "Each subcommand's options, as \\fB$name\\fR \\fISUBCOMMAND\\fR \\fB\\-\\-help\\fR prints them."
  describe
} >"$tmp/commands.h2m"
[[ $(wc -l <"$tmp/commands.h2m") -gt 2 ]] || { echo "$0: $name --help lists no subcommands" >&2; exit 1; }

help2man --no-info --section="$section" --include="$tmp/commands.h2m" --include="$include" \
  --output="$tmp/page" "$tmp/$name"
# help2man and CLI11's usage lines name the program by its path; the page is about the
# installed name.
sed -i -e "s|$tmp/||g" -e "s|$program|$name|g" "$tmp/page"
if warnings=$(groff -ww -man -z "$tmp/page" 2>&1) && [[ -z $warnings ]]; then
  gzip -9n <"$tmp/page" >"$out.tmp" && mv "$out.tmp" "$out"
else
  echo "$0: the man page of $name has roff warnings:" >&2
  echo "$warnings" >&2
  exit 1
fi
