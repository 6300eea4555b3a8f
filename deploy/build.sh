#!/bin/bash
# Configures and builds into build/ (Release with debug info) after installing what is
# missing. usage: deploy/build.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/deploy/bootstrap.sh"
cmake --preset default -S "$root" >/dev/null
cmake --build "$root/build" -j"$(nproc)"
