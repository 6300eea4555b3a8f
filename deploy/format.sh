#!/bin/bash
# Formats the project's C++ sources with .clang-format (clang-format from Debian 12), or with
# --check lists the files that differ and exits non-zero (CI).
# usage: deploy/format.sh [--check]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
command -v clang-format >/dev/null || "$root/deploy/install-missing.sh" format clang-format
cd "$root"
mapfile -t sources < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = "--check" ]; then
  if ! report=$(clang-format --dry-run --Werror "${sources[@]}" 2>&1); then
    echo "format: these files differ from .clang-format (deploy/format.sh formats them):"
    grep -oE '^[^ :]+:[0-9]+:[0-9]+: error' <<<"$report" | cut -d: -f1 | sort -u
    exit 1
  fi
  echo "format: all ${#sources[@]} sources follow .clang-format"
else
  clang-format -i "${sources[@]}"
fi
