#!/bin/bash
# Cross-builds Hatchlight for aarch64 (Raspberry Pi 4/5, Debian 12 arm64) into build-aarch64/
# against an arm64 Debian 12 sysroot, runs the unit tests under qemu-aarch64 (qemu-user-static),
# builds the _arm64.deb packages (deploy/make-debs.sh) and checks them against the amd64 build:
# a frame drawn under qemu against the golden image (tests/cross/emulated_frame.sh), the arm64
# daemon driving the arm64 kiosk (tests/cross/emulated_kiosk.sh), the same files and features in
# both architectures' packages (tests/install/same_packages_test.sh). Each step prints its time.
#
# The target's libraries live in a sysroot (mmdebstrap, HATCHLIGHT_AARCH64_SYSROOT, default
# /var/cache/hatchlight/sysroot-arm64-bookworm, made once and remade when the list below
# changes), not as :arm64 multiarch packages: Debian 12's libopencv-imgcodecs406 needs libgdal32
# and the OSC backend liblo-dev, neither Multi-Arch: same, so their :arm64 packages would remove
# the build machine's amd64 ones.
# AMD64_BUILD (default build/) is the amd64 build the checks compare with; what they need of it
# is built there if missing (in CI, deploy/test.sh has built it). AMD64_DEBS: a folder with that
# build's _amd64.deb packages to compare with instead of making them again (.ci/run: the install
# test's, BUILD/install-test/debs, made minutes before in deploy/test.sh); used only if it holds
# all three and they are newer than the programs they package, else they are made here.
# HATCHLIGHT_CROSS_ONLY=tools or =sysroot stops after that step (.ci/run prepares the sysroot
# in the background while the amd64 build runs: it waits on the network, not the cores).
# HATCHLIGHT_WERROR=1 and HATCHLIGHT_LINE_TABLES=1 as for deploy/build.sh.
# usage: deploy/cross-test-aarch64.sh [extra ctest arguments]   (as root, or with sudo)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
as_root=()
(( EUID == 0 )) || as_root=(sudo)
step_started=$SECONDS
step_done() {
  echo "cross-test-aarch64: $1 took $(( SECONDS - step_started )) s"
  step_started=$SECONDS
}

# The amd64 build's libraries (deploy/bootstrap.sh), for the target, and Mesa's llvmpipe to draw
# with under qemu. Header-only ones too: the sysroot is the only place the build looks.
target_packages=(
  libc6-dev libstdc++-12-dev
  libegl-dev libgles-dev libgbm-dev libdrm-dev libpng-dev
  libspdlog-dev libfmt-dev libtomlplusplus-dev libglm-dev libcli11-dev nlohmann-json3-dev
  libgpiod-dev libhidapi-dev libudev-dev libsystemd-dev libmosquitto-dev liblo-dev
  libassimp-dev libmeshoptimizer-dev
  libcamera-dev libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libopencv-videoio-dev
  libgtest-dev libbenchmark-dev
  libegl-mesa0 libgl1-mesa-dri libgles2 libegl1 libgbm1
)
host_tools=(crossbuild-essential-arm64 qemu-user-static mmdebstrap cmake pkg-config help2man)

"$root/deploy/install-missing.sh" cross-test-aarch64 "${host_tools[@]}"
step_done "installing the build machine's tools"
[[ ${HATCHLIGHT_CROSS_ONLY:-} == tools ]] && exit 0

sysroot=${HATCHLIGHT_AARCH64_SYSROOT:-/var/cache/hatchlight/sysroot-arm64-bookworm}
export HATCHLIGHT_AARCH64_SYSROOT=$sysroot
wanted=$(printf '%s\n' "${target_packages[@]}" | sort | tr '\n' ' ')
if [[ ! -f $sysroot/.hatchlight-packages || $(cat "$sysroot/.hatchlight-packages") != "$wanted" ]]
then
  echo "cross-test-aarch64: making the arm64 sysroot $sysroot"
  "${as_root[@]}" rm -rf "$sysroot.new"
  # chrootless: dpkg unpacks and registers the packages (its database is dpkg-shlibdeps' source
  # for the packages' Depends) without running arm64 maintainer scripts.
  "${as_root[@]}" mmdebstrap --quiet --mode=chrootless --variant=custom --architectures=arm64 \
    --include="$(IFS=,; echo "${target_packages[*]}")" bookworm "$sysroot.new" \
    "deb http://deb.debian.org/debian bookworm main" \
    "deb http://deb.debian.org/debian bookworm-updates main" \
    "deb http://deb.debian.org/debian-security bookworm-security main"
  echo "$wanted" | "${as_root[@]}" tee "$sysroot.new/.hatchlight-packages" >/dev/null
  "${as_root[@]}" rm -rf "$sysroot"
  "${as_root[@]}" mv "$sysroot.new" "$sysroot"
fi
step_done "the arm64 sysroot"
[[ ${HATCHLIGHT_CROSS_ONLY:-} == sysroot ]] && exit 0

jobs=${JOBS:-$(nproc)}
build="$root/build-aarch64"
# HATCHLIGHT_WERROR=1 and HATCHLIGHT_LINE_TABLES=1 (CI) as in deploy/build.sh.
options=(-DCMAKE_COMPILE_WARNING_AS_ERROR="$([ "${HATCHLIGHT_WERROR:-0}" = 1 ] && echo ON || echo OFF)")
if [ "${HATCHLIGHT_LINE_TABLES:-0}" = 1 ]; then
  options+=(-DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
            -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG")
fi
cmake --preset aarch64 -S "$root" -DHATCHLIGHT_AARCH64_SYSROOT="$sysroot" "${options[@]}" >/dev/null
# The unit tests first (everything under tests/unit, and the libraries they link), then the
# two executables the packages ship.
make -C "$build/tests/unit" -j"$jobs" --no-print-directory >/dev/null
step_done "building the unit tests"

# Unit tests need no GL and no devices. ctest runs the arm64 executables through
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-aarch64-static -L SYSROOT).
# A test that hangs under qemu-user fails after TEST_TIMEOUT s instead of stalling the run.
# Not under qemu-user (they run in the amd64 build): child processes (util::run_child_process
# and the isolated model import: glibc's posix_spawn relies on CLONE_VM|CLONE_VFORK, which
# qemu-user runs as a plain fork, so a failed exec is not reported; and an arm64 child cannot be
# exec'd without binfmt_misc, which a container lacks), and reading /proc/self/maps, which qemu
# writes for its guest. TEST_EXCLUDE (a ctest regex) leaves out more.
qemu_user_limits='^(ChildProcess\.|ModelImportIsolation\.|InputFileTest\.ReadsAtMostTheCapOfAFileWhoseSizeIsNotKnown$)'
ctest --test-dir "$build/tests/unit" -L unit --output-on-failure -j"$jobs" \
  --timeout "${TEST_TIMEOUT:-60}" -E "$qemu_user_limits${TEST_EXCLUDE:+|$TEST_EXCLUDE}" "$@"
step_done "the unit tests under qemu-aarch64"

# The kiosk's packages, hatchlight-{renderer,inputd,camera-libcamera}_*_arm64.deb (make-debs.sh builds
# only what they hold; the man pages' help2man runs the arm64 programs under qemu-aarch64).
# dpkg-shlibdeps reads the sysroot's dpkg database: wrappers first on PATH give it the
# sysroot's libraries and database (dpkg-query answers for paths inside the sysroot).
wrappers="$build/sysroot-dpkg"
mkdir -p "$wrappers"
cat >"$wrappers/dpkg-shlibdeps" <<SH
#!/bin/sh
exec /usr/bin/dpkg-shlibdeps --admindir="$sysroot/var/lib/dpkg" \\
  -l"$sysroot/usr/lib/aarch64-linux-gnu" -l"$sysroot/lib/aarch64-linux-gnu" "\$@"
SH
cat >"$wrappers/dpkg-query" <<SH
#!/bin/bash
args=(); for arg; do args+=("\${arg#"$sysroot"}"); done
/usr/bin/dpkg-query "\${args[@]}" | sed "s#: /#: $sysroot/#"
exit \${PIPESTATUS[0]}
SH
chmod +x "$wrappers/dpkg-shlibdeps" "$wrappers/dpkg-query"
PATH="$wrappers:$PATH" JOBS=$jobs "$root/deploy/make-debs.sh" "$build" "$build/debs"
step_done "building hatchlight, hatchlight-inputd and the _arm64.deb packages"

# The amd64 side of the comparisons: the tone comparison tool, the programs and packages.
amd64=${AMD64_BUILD:-$root/build}
[[ -f $amd64/CMakeCache.txt ]] || cmake --preset default -S "$root" >/dev/null
cmake --build "$amd64" --target frame-tone-compare hatchlight -j"$jobs" >/dev/null
# Whether folder $1 holds the three _amd64.deb packages, each newer than what they package of
# the amd64 build.
amd64_debs_current() {
  local package deb built
  for package in hatchlight-renderer hatchlight-inputd hatchlight-camera-libcamera; do
    deb=$(compgen -G "$1/${package}_*_amd64.deb" | head -n 1) || return 1
    for built in render/hatchlight firmware-host/inputd/hatchlight-inputd \
        firmware-host/camera/libcamera_plugin/hatchlight-camera-libcamera.so \
        modules/hatchlight-camera-file.so modules/hatchlight-image-codecs.so; do
      [[ $deb -nt $amd64/$built ]] || return 1
    done
  done
}
if [[ -n ${AMD64_DEBS:-} ]] && amd64_debs_current "$AMD64_DEBS"; then
  amd64_debs=$AMD64_DEBS
  step_done "the amd64 side (frame-tone-compare; the _amd64.deb packages of $amd64_debs)"
else
  [[ -z ${AMD64_DEBS:-} ]] || echo "cross-test-aarch64: $AMD64_DEBS lacks current packages"
  amd64_debs=$amd64/debs-amd64
  JOBS=$jobs "$root/deploy/make-debs.sh" "$amd64" "$amd64_debs" >/dev/null
  step_done "the amd64 side (frame-tone-compare, _amd64.deb packages)"
fi

"$root/tests/install/same_packages_test.sh" "$build/debs" "$amd64_debs" "$sysroot"
step_done "the same files and features in the arm64 and amd64 packages"
"$root/tests/cross/emulated_frame.sh" "$build/render/hatchlight" "$sysroot" "$amd64" "$root"
step_done "an arm64 frame under qemu-aarch64 against the golden image"
"$root/tests/cross/emulated_kiosk.sh" "$build/render/hatchlight" \
  "$build/firmware-host/inputd/hatchlight-inputd" "$sysroot" "$root"
step_done "the arm64 daemon driving the arm64 kiosk under qemu-aarch64"
