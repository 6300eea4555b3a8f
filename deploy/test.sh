#!/bin/bash
# Installs what is missing, builds, and runs every test (ctest).
# usage: deploy/test.sh [extra ctest arguments]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j"$(nproc)" "$@"
