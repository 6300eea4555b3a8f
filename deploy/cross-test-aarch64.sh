#!/bin/bash
# Cross-builds Hatchlight for aarch64 (Raspberry Pi 4/5, Debian 12 arm64) into build-aarch64/,
# runs the unit tests under qemu-aarch64 (qemu-user-static), then builds the two executables
# and the _arm64.deb packages. Installs what is missing:
# crossbuild-essential-arm64, qemu-user-static and the arm64 (:arm64) -dev libraries that
# deploy/bootstrap.sh lists for the host.
# usage: deploy/cross-test-aarch64.sh [extra ctest arguments]   (as root, or with sudo)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
as_root=()
(( EUID == 0 )) || as_root=(sudo)

# Same libraries as deploy/bootstrap.sh, for the target (header-only ones are
# architecture-independent and come from the host list).
target_libs=(
  libegl-dev libgles-dev libgbm-dev libdrm-dev libpng-dev
  libspdlog-dev libfmt-dev libtomlplusplus-dev
  libgpiod-dev libhidapi-dev libudev-dev libsystemd-dev libmosquitto-dev liblo-dev
  libassimp-dev libmeshoptimizer-dev
  libcamera-dev libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libopencv-videoio-dev
  libgtest-dev libbenchmark-dev
)
host_tools=(crossbuild-essential-arm64 qemu-user-static cmake pkg-config
  libglm-dev libcli11-dev nlohmann-json3-dev help2man)

missing=()
for package in "${host_tools[@]}" "${target_libs[@]/%/:arm64}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$package")
done
if (( ${#missing[@]} > 0 )); then
  echo "cross-test-aarch64: installing ${missing[*]}"
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    "${as_root[@]}" dpkg --add-architecture arm64
  fi
  # Third-party sources may not carry arm64; only the Debian archive has to answer.
  "${as_root[@]}" apt-get update -qq || true
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
fi

jobs=${JOBS:-$(nproc)}
build="$root/build-aarch64"
cmake --preset aarch64 -S "$root" >/dev/null
# The unit tests first (everything under tests/unit, and the libraries they link), then the
# two executables the packages ship.
start=$(date +%s)
make -C "$build/tests/unit" -j"$jobs" --no-print-directory >/dev/null
echo "cross-test-aarch64: unit tests built in $(( $(date +%s) - start )) s"

# Unit tests need no GL and no devices. ctest runs the arm64 executables through
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-aarch64-static; the :arm64 loader and libraries).
start=$(date +%s)
# A test that hangs under qemu-user fails after TEST_TIMEOUT s instead of stalling the run.
ctest --test-dir "$build/tests/unit" -L unit --output-on-failure -j"$jobs" \
  --timeout "${TEST_TIMEOUT:-60}" "$@"
echo "cross-test-aarch64: unit tests under qemu-aarch64 took $(( $(date +%s) - start )) s"

start=$(date +%s)
cmake --build "$build" --target hatchlight hatchlight-inputd -j"$jobs" >/dev/null
qemu-aarch64-static "$build/render/hatchlight" --help >/dev/null
echo "cross-test-aarch64: hatchlight and hatchlight-inputd built in $(( $(date +%s) - start )) s"

# The kiosk's packages, hatchlight-{renderer,inputd}_*_arm64.deb (deploy/make-debs.sh builds
# only what they hold, not every test; the man pages' help2man runs the arm64 programs under
# qemu-aarch64, CMAKE_CROSSCOMPILING_EMULATOR).
"$root/deploy/make-debs.sh" "$build" "$build"
