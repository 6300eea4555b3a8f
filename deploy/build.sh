#!/bin/bash
# Configures and builds into build/ (Release with debug info) after installing what is
# missing. With HATCHLIGHT_WERROR=1 (CI) a compiler warning fails the build.
# usage: deploy/build.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/bootstrap.sh"
cmake --preset default -S "$root" \
  -DCMAKE_COMPILE_WARNING_AS_ERROR="$([ "${HATCHLIGHT_WERROR:-0}" = 1 ] && echo ON || echo OFF)" >/dev/null
cmake --build "$root/build" -j"$(nproc)"
