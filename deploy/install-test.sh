#!/bin/bash
# The packages' whole life in a clean Debian 12 root (debootstrap, chroot): what a
# technician's `apt install ./hatchlight-*.deb`, a later upgrade, `apt remove` and
# `apt purge` do on a kiosk, minus the display and a running systemd.
#
# usage: deploy/install-test.sh [BUILD_DIR]        (as root; BUILD_DIR defaults to build/)
#
# 1. deploy/make-debs.sh makes the .debs twice: the build's version and an older one
#    (HATCHLIGHT_INSTALL_TEST_OLD_VERSION, default 0.0.1: same programs, lower version);
#    deploy/lint-debs.sh runs lintian on the current ones (errors and warnings fail).
# 2. A minimal bookworm root (deploy/clean-root.sh) is made once with debootstrap and cached
#    as BUILD_DIR/install-test/bookworm-root.tar (reruns unpack it); the .debs' dependencies
#    that apt downloads are cached in BUILD_DIR/install-test/apt-archives.
# 3. In a chroot: the dependencies, then a snapshot of the file list; install the old .debs,
#    edit both conffiles, upgrade to the current .debs (the edits stay), the installed checks
#    (user, conffiles, units enabled, man pages render, bash completion, --version, a PNG
#    rendered as the service user), reinstall, remove (programs gone, conffiles and
#    enablement kept, units stopped), purge the renderer (the shared user stays for the
#    daemon's configuration), purge the daemon (nothing left: every file not in the snapshot
#    is listed as a failure, and the user, group and deb-systemd-helper state).
#
# systemd does not run in a chroot: the scripts find no /run/systemd/system, start nothing,
# and deb-systemd-helper still records enablement (the links in /etc/systemd/system/*.wants).
# From the reinstall on, the test makes /run/systemd/system, so the scripts call
# deb-systemd-invoke, which asks policy-rc.d: the test's policy-rc.d records each "UNIT
# ACTION" and refuses (exit 101), and a stand-in systemctl records daemon-reload. So what the
# scripts ask systemd to do (restart, stop) is checked, through policy-rc.d as on a real
# system; the units themselves in a booted system are a systemd-in-container test's job.
#
# HATCHLIGHT_DEBIAN_MIRROR=URL overrides the mirror.
# Exit status: 0 passed, 1 failed, 77 skipped (not root, or the mirror can't be reached).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
work="$build/install-test"
old_version=${HATCHLIGHT_INSTALL_TEST_OLD_VERSION:-0.0.1}
started=$(date +%s)

say() { echo "install-test: $*"; }
elapsed() { echo "$(( $(date +%s) - started )) s"; }
clean_root_skip() { say "SKIPPED: $*"; exit 77; }
# shellcheck source=deploy/clean-root.sh
source "$root/deploy/clean-root.sh"
(( EUID == 0 )) || clean_root_skip "needs root (debootstrap, chroot, mount)"

# --- the packages -----------------------------------------------------------------------
say "building the .deb packages in $build (and $old_version-1 to upgrade from)"
mapfile -t old_debs < <("$root/deploy/make-debs.sh" "$build" "$work/old-debs" "$old_version")
mapfile -t debs < <("$root/deploy/make-debs.sh" "$build" "$work/debs")
# renderer, daemon, camera plugin (deploy/make-debs.sh's order)
(( ${#old_debs[@]} == 3 && ${#debs[@]} == 3 )) || { say "FAILED: make-debs.sh"; exit 1; }
say "${debs[*]##*/} ($(elapsed))"

failures=0
fail() { say "FAILED: $*"; failures=$((failures + 1)); }
check() {
  local what=$1; shift
  if "$@" >/dev/null 2>&1; then say "ok: $what"; else fail "$what"; fi
}

say "lintian ${debs[*]##*/}"
lint_status=0
"$root/deploy/lint-debs.sh" "${debs[@]}" >"$work/lintian.log" 2>&1 || lint_status=$?
sed 's/^/  /' "$work/lintian.log"
case $lint_status in
  0) say "ok: lintian: no errors or warnings ($(elapsed))" ;;
  77) say "lintian can't be installed: not checked" ;;
  *) fail "lintian found errors or warnings (above)" ;;
esac

# --- the clean root (cached) and the chroot ----------------------------------------------
clean_root_prepare "$work"
clean_root_chroot
chroot_dir=$clean_root
mkdir -p "$chroot_dir/tmp/debs/old" "$chroot_dir/tmp/debs/new"
cp "${old_debs[@]}" "$chroot_dir/tmp/debs/old/"
cp "${debs[@]}" "$chroot_dir/tmp/debs/new/"
cp "$root/tests/install/completion_test.sh" "$chroot_dir/tmp/"

# What the scripts ask systemd to do, recorded (see above): deb-systemd-invoke asks
# policy-rc.d first, which logs "UNIT ACTION" and still refuses; systemd is not installed in
# the root, so a stand-in /usr/bin/systemctl logs the rest (daemon-reload).
calls="$chroot_dir/tmp/systemd-calls.log"
printf '#!/bin/sh\necho "policy-rc.d $*" >>/tmp/systemd-calls.log\nexit 101\n' >"$chroot_dir/usr/sbin/policy-rc.d"
[[ ! -e $chroot_dir/usr/bin/systemctl ]] || { say "FAILED: the clean root has systemd; the test expects none"; exit 1; }
in_root() { clean_root_run "$@"; }
apt_log="$work/apt.log"
: >"$apt_log"
apt_get() {
  if ! in_root apt-get "$@" >>"$apt_log" 2>&1; then
    # The cached package lists may be older than the mirror: refresh once and retry.
    in_root apt-get update -qq >>"$apt_log" 2>&1
    in_root apt-get "$@" >>"$apt_log" 2>&1 || { tail -n 30 "$apt_log"; say "FAILED: apt-get $*"; exit 1; }
  fi
}
# The .debs' paths inside the root.
inside_new=("${debs[@]/#*\//\/tmp\/debs\/new\/}")
inside_old=("${old_debs[@]/#*\//\/tmp\/debs\/old\/}")
# shellcheck disable=SC2016  # dpkg-query's ${...}, not the shell's
version_of() { in_root dpkg-query -W -f='${Version}' "$1" 2>/dev/null; }
# shellcheck disable=SC2016
status_of() {
  local status
  status=$(in_root dpkg-query -W -f='${db:Status-Status}' "$1" 2>/dev/null || true)
  echo "${status:-not-installed}"
}

# What the root holds apart from our packages: the dependencies installed, apt's and dpkg's
# own records, logs and temporary files left out.
file_list() {
  (cd "$chroot_dir" && find . -xdev \( -path ./proc -o -path ./dev -o -path ./tmp -o -path ./run \
      -o -path ./var/cache/apt -o -path ./var/lib/apt -o -path ./var/lib/dpkg -o -path ./var/log \) -prune \
      -o -print | grep -vE '^\./etc/(passwd|group|shadow|gshadow|subuid|subgid)-$' | sort)
}
say "the dependencies: apt-get install (cached in $clean_root_archives)"
dependencies=$(for deb in "${debs[@]}"; do dpkg-deb -f "$deb" Depends; echo ", "; done)
mapfile -t dependency_names < <(tr ',|' '\n' <<<"$dependencies" | sed 's/(.*)//; s/[[:space:]]//g' | grep . | sort -u)
apt_get install -y -qq --no-install-recommends "${dependency_names[@]}"
file_list >"$work/files-before"

# --- install the older version, edit the conffiles, upgrade -----------------------------
say "apt-get install ${old_debs[*]##*/}"
apt_get install -y -qq --no-install-recommends "${inside_old[@]}"
check "installed $old_version-1" test "$(version_of hatchlight-renderer)" = "$old_version-1"
renderer_edit="# install-test: a technician's edit"
daemon_edit="# install-test: another edit"
echo "$renderer_edit" >>"$chroot_dir/etc/hatchlight/hatchlight.toml"
echo "$daemon_edit" >>"$chroot_dir/etc/hatchlight/inputd.toml"
new_version=$(dpkg-deb -f "${debs[0]}" Version)
say "upgrade: apt-get install ${debs[*]##*/}"
apt_get install -y -qq --no-install-recommends "${inside_new[@]}"
check "upgraded hatchlight-renderer to $new_version" test "$(version_of hatchlight-renderer)" = "$new_version"
check "upgraded hatchlight-inputd to $new_version" test "$(version_of hatchlight-inputd)" = "$new_version"
edits_kept() {
  check "$1: the edit of hatchlight.toml kept" grep -qxF "$renderer_edit" "$chroot_dir/etc/hatchlight/hatchlight.toml"
  check "$1: the edit of inputd.toml kept" grep -qxF "$daemon_edit" "$chroot_dir/etc/hatchlight/inputd.toml"
}
edits_kept "upgrade"
check "upgrade: no .dpkg-dist/.dpkg-old beside them" \
  test -z "$(find "$chroot_dir/etc/hatchlight" -name '*.dpkg-*')"

# --- the installed packages -------------------------------------------------------------
check "user hatchlight exists" in_root getent passwd hatchlight
check "group hatchlight exists" in_root getent group hatchlight
check "user hatchlight's primary group is hatchlight" \
  test "$(in_root id -gn hatchlight)" = hatchlight
check "hatchlight.toml is hatchlight-renderer's conffile" \
  grep -qx /etc/hatchlight/hatchlight.toml "$chroot_dir/var/lib/dpkg/info/hatchlight-renderer.conffiles"
check "inputd.toml is hatchlight-inputd's conffile" \
  grep -qx /etc/hatchlight/inputd.toml "$chroot_dir/var/lib/dpkg/info/hatchlight-inputd.conffiles"
check "units installed" test -f "$chroot_dir/lib/systemd/system/hatchlight.service" \
  -a -f "$chroot_dir/lib/systemd/system/hatchlight-inputd.service" \
  -a -f "$chroot_dir/lib/systemd/system/hatchlight-bench.service"
wants=$chroot_dir/etc/systemd/system
enabled() {
  check "$1: hatchlight.service enabled" test -L "$wants/multi-user.target.wants/hatchlight.service"
  check "$1: hatchlight-inputd.service enabled" test -L "$wants/multi-user.target.wants/hatchlight-inputd.service"
  check "$1: hatchlight-bench.service enabled (wanted by hatchlight.service)" \
    test -L "$wants/hatchlight.service.wants/hatchlight-bench.service"
}
enabled "install"
check "udev rules installed" test -f "$chroot_dir/lib/udev/rules.d/70-hatchlight.rules"
# The camera plugin where the programs look for it; only it links libcamera.
check "camera plugin installed" \
  test -n "$(find "$chroot_dir"/usr/lib/*/hatchlight -name hatchlight-camera-libcamera.so 2>/dev/null)"
for program in hatchlight hatchlight-inputd; do
  check "$program links no libcamera (the plugin does)" \
    test -z "$(in_root ldd /usr/bin/$program | grep libcamera)"
done
# OpenCV's I/O modules are loaded only when used, from modules beside the camera plugin: the
# file camera plugin (videoio, hatchlight-inputd's) and the image codecs (imgcodecs, the
# renderer's); neither program maps them at start.
check "file camera plugin installed (hatchlight-inputd)" \
  test -n "$(find "$chroot_dir"/usr/lib/*/hatchlight -name hatchlight-camera-file.so 2>/dev/null)"
check "image codecs module installed (hatchlight-renderer)" \
  test -n "$(find "$chroot_dir"/usr/lib/*/hatchlight -name hatchlight-image-codecs.so 2>/dev/null)"
for program in hatchlight hatchlight-inputd; do
  check "$program loads no OpenCV videoio or imgcodecs at start (its modules do, when used)" \
    test -z "$(in_root ldd /usr/bin/$program | grep -E 'libopencv_(videoio|imgcodecs)')"
done
project_version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
# The installed programs are the build's: the same version, git description and features.
for program in render/hatchlight firmware-host/inputd/hatchlight-inputd; do
  name=${program##*/}
  installed=$(in_root /usr/bin/"$name" --version)
  check "$name --version starts '$name $project_version'" \
    test "${installed#"$name $project_version"}" != "$installed"
  check "$name --version is the build's (${installed//$'\n'/; })" \
    test "$installed" = "$("$build/$program" --version)"
done

for page in man1/hatchlight.1 man5/hatchlight.toml.5 man8/hatchlight-inputd.8 man5/inputd.toml.5; do
  file="$chroot_dir/usr/share/man/$page.gz"
  if [[ ! -f $file ]]; then fail "man page $page.gz installed"; continue; fi
  warnings=$(MANWIDTH=80 man --warnings -l "$file" 2>&1 >/dev/null || echo "man failed")
  check "man page $page.gz renders without warnings${warnings:+: $warnings}" test -z "$warnings"
done
check "hatchlight(1) covers the subcommands" \
  grep -q 'hatchlight ctl set' <(zcat "$chroot_dir/usr/share/man/man1/hatchlight.1.gz")
for program in hatchlight hatchlight-inputd; do
  check "bash completion for $program installed" \
    test -f "$chroot_dir/usr/share/bash-completion/completions/$program"
done
completion_log="$work/completion.log"
if in_root bash /tmp/completion_test.sh /usr/share/bash-completion/completions/hatchlight \
     >"$completion_log" 2>&1; then
  say "ok: the installed completion completes (tests/install/completion_test.sh)"
else
  sed 's/^/  /' "$completion_log"; fail "the installed completion"
fi

# The renderer, as the service user, headless (surfaceless EGL, Mesa llvmpipe).
say "hatchlight render --scene default --width 320 --height 180 --out /tmp/x"
if chroot --userspec=hatchlight:hatchlight "$chroot_dir" /usr/bin/env -i \
     PATH=/usr/bin:/bin HOME=/tmp LIBGL_ALWAYS_SOFTWARE=1 \
     /usr/bin/hatchlight render --scene default --width 320 --height 180 --out /tmp/x \
     >"$work/render.log" 2>&1; then
  say "ok: hatchlight render ran"
else
  cat "$work/render.log"; fail "hatchlight render"
fi
png="$chroot_dir/tmp/x/frame-0000.png"
check "the rendered PNG exists" test -s "$png"
check "it is a PNG" test "$(head -c 8 "$png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a
# A shipped scene lit by a Radiance .hdr probe: its pixels come through the installed image
# codecs module, found where the program looks for it.
say "hatchlight render --scene /usr/share/hatchlight/scenes/hard/environment_sun.toml (a .hdr probe)"
if chroot --userspec=hatchlight:hatchlight "$chroot_dir" /usr/bin/env -i \
     PATH=/usr/bin:/bin HOME=/tmp LIBGL_ALWAYS_SOFTWARE=1 /usr/bin/hatchlight render \
     --scene /usr/share/hatchlight/scenes/hard/environment_sun.toml --width 160 --height 90 \
     --out /tmp/sun >"$work/render-hdr.log" 2>&1; then
  say "ok: the .hdr probe read through the installed image codecs module"
else
  cat "$work/render-hdr.log"; fail "hatchlight render of a .hdr-lit scene"
fi

# --- reinstall, with systemd "running" (what the scripts ask is recorded) ----------------
check "install and upgrade without systemd: no start asked" test ! -s "$calls"
mkdir -p "$chroot_dir/run/systemd/system"
printf '#!/bin/sh\necho "systemctl $*" >>/tmp/systemd-calls.log\n' >"$chroot_dir/usr/bin/systemctl"
chmod +x "$chroot_dir/usr/bin/systemctl"
: >"$calls"
say "apt-get install --reinstall ${debs[*]##*/} (with /run/systemd/system)"
apt_get install -y -qq --no-install-recommends --reinstall "${inside_new[@]}"
check "reinstall: asks to restart hatchlight.service (policy-rc.d asked)" \
  grep -qx "policy-rc.d hatchlight.service restart" "$calls"
check "reinstall: asks to restart hatchlight-inputd.service (policy-rc.d asked)" \
  grep -qx "policy-rc.d hatchlight-inputd.service restart" "$calls"
check "reinstall: systemctl daemon-reload" grep -qx "systemctl --system daemon-reload" "$calls"
check "reinstall: stops nothing" test -z "$(grep stop "$calls")"
edits_kept "reinstall"
enabled "reinstall"

# --- remove ------------------------------------------------------------------------------
: >"$calls"
say "apt-get remove hatchlight-renderer hatchlight-inputd hatchlight-camera-libcamera"
apt_get remove -y -qq hatchlight-renderer hatchlight-inputd hatchlight-camera-libcamera
check "remove: the camera plugin gone (it has no configuration)" \
  test "$(status_of hatchlight-camera-libcamera)" = not-installed
check "remove: both packages keep only their configuration" \
  test "$(status_of hatchlight-renderer) $(status_of hatchlight-inputd)" = "config-files config-files"
check "remove: programs gone" test ! -e "$chroot_dir/usr/bin/hatchlight" -a ! -e "$chroot_dir/usr/bin/hatchlight-inputd"
check "remove: unit files gone" test ! -e "$chroot_dir/lib/systemd/system/hatchlight.service"
check "remove: asks to stop hatchlight.service" grep -qx "policy-rc.d hatchlight.service stop" "$calls"
check "remove: asks to stop hatchlight-inputd.service" grep -qx "policy-rc.d hatchlight-inputd.service stop" "$calls"
check "remove: conffiles kept" test -f "$chroot_dir/etc/hatchlight/hatchlight.toml" -a -f "$chroot_dir/etc/hatchlight/inputd.toml"
edits_kept "remove"
check "remove: user hatchlight kept (configuration still there)" in_root getent passwd hatchlight

# --- purge: nothing left -----------------------------------------------------------------
# What the bench leaves at run time (systemd's CacheDirectory=), for purge to remove.
mkdir -p "$chroot_dir/var/cache/hatchlight"
echo table >"$chroot_dir/var/cache/hatchlight/bench-table.json"
in_root chown -R hatchlight:hatchlight /var/cache/hatchlight
# One at a time: the first purged keeps the user and group the other's configuration needs.
say "apt-get purge hatchlight-renderer"
apt_get purge -y -qq hatchlight-renderer
check "purge renderer: hatchlight.toml gone" test ! -e "$chroot_dir/etc/hatchlight/hatchlight.toml"
check "purge renderer: /var/cache/hatchlight gone" test ! -e "$chroot_dir/var/cache/hatchlight"
check "purge renderer: hatchlight.service no longer enabled" \
  test ! -e "$wants/multi-user.target.wants/hatchlight.service" -a ! -e "$wants/hatchlight.service.wants"
check "purge renderer: inputd.toml kept (hatchlight-inputd is only removed)" \
  test -f "$chroot_dir/etc/hatchlight/inputd.toml"
check "purge renderer: user hatchlight kept for hatchlight-inputd" in_root getent passwd hatchlight
say "apt-get purge hatchlight-inputd"
apt_get purge -y -qq hatchlight-inputd
check "purge: packages gone" \
  test "$(status_of hatchlight-renderer) $(status_of hatchlight-inputd)" = "not-installed not-installed"
check "purge: user hatchlight gone" test -z "$(in_root getent passwd hatchlight)"
check "purge: group hatchlight gone" test -z "$(in_root getent group hatchlight)"
check "purge: no deb-systemd-helper state" \
  test -z "$(find "$chroot_dir/var/lib/systemd/deb-systemd-helper-enabled" "$chroot_dir/var/lib/systemd/deb-systemd-helper-masked" -name '*hatchlight*' 2>/dev/null)"
rm -f "$chroot_dir/usr/bin/systemctl"  # the test's stand-in, not the packages'
file_list >"$work/files-after"
leftovers=$(comm -13 "$work/files-before" "$work/files-after")
if [[ -z $leftovers ]]; then
  say "ok: purge: no file or directory left behind (/etc/hatchlight, /var/cache/hatchlight, enablement links ...)"
else
  fail "purge left these behind:"
  while read -r leftover; do echo "  ${leftover#.}"; done <<<"$leftovers"
fi

say "$(elapsed)"
if (( failures > 0 )); then say "FAILED: $failures check(s)"; exit 1; fi
say "passed"
