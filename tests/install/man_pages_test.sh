#!/bin/bash
# The four man pages the packages ship are in MAN_DIR (build/man, target hatchlight-man) and
# render without warnings, as lintian's and man's checks read them; hatchlight(1) has a
# subsection for each subcommand.
# usage: man_pages_test.sh MAN_DIR
set -uo pipefail
dir=$1
failures=0
for page in hatchlight.1 hatchlight-inputd.8 hatchlight.toml.5 inputd.toml.5; do
  file="$dir/$page.gz"
  if [[ ! -f $file ]]; then
    echo "FAILED: $file missing (help2man missing? deploy/bootstrap.sh installs it)"
    failures=$((failures + 1)); continue
  fi
  warnings=$(MANWIDTH=80 man --warnings -l "$file" 2>&1 >/dev/null; zcat "$file" | groff -ww -man -z 2>&1)
  if [[ -n $warnings ]]; then
    echo "FAILED: $page: $warnings"; failures=$((failures + 1))
  else
    echo "ok: $page renders without warnings"
  fi
done
for section in "hatchlight render" "hatchlight ctl set" "hatchlight ctl room" "hatchlight bench"; do
  if zcat "$dir/hatchlight.1.gz" 2>/dev/null | grep -qF ".SS \"$section\""; then
    echo "ok: hatchlight(1) has $section"
  else
    echo "FAILED: hatchlight(1) has no subsection $section"; failures=$((failures + 1))
  fi
done
(( failures == 0 )) || { echo "FAILED: $failures check(s)"; exit 1; }
echo "passed"
