#!/bin/bash
# Configures and builds into build/ (Release with debug info) after installing what is
# missing. With HATCHLIGHT_WERROR=1 (CI) a compiler warning fails the build; with
# HATCHLIGHT_LINE_TABLES=1 (CI) the debug info is line tables only (-g1: backtraces still name
# file and line, the build is faster).
# usage: deploy/build.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/bootstrap.sh"
options=(-DCMAKE_COMPILE_WARNING_AS_ERROR="$([ "${HATCHLIGHT_WERROR:-0}" = 1 ] && echo ON || echo OFF)")
if [ "${HATCHLIGHT_LINE_TABLES:-0}" = 1 ]; then
  options+=(-DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
            -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG")
fi
cmake --preset default -S "$root" "${options[@]}" >/dev/null
cmake --build "$root/build" -j"$(nproc)"
