#!/bin/bash
# HATCHLIGHT_REQUIRE_ALL_FEATURES (set by the package and cross builds): a configure that would
# leave a kiosk backend out stops and names it; the same configure without the option goes on
# and lists what it left out. OpenCV is hidden by pointing its include directory at an empty one.
# usage: require_all_features_test.sh SOURCE_DIR
set -euo pipefail
source_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/no-opencv"
configure() {
  cmake -S "$source_dir" -B "$work/build-$1" -DHATCHLIGHT_BUILD_TESTS=OFF \
    -DHATCHLIGHT_MAN_PAGES=OFF -DHATCHLIGHT_OPENCV_INCLUDE_DIR="$work/no-opencv" "${@:2}" \
    >"$work/$1.log" 2>&1
}

if configure required -DHATCHLIGHT_REQUIRE_ALL_FEATURES=ON; then
  echo "FAILED: configure went on with OpenCV missing and HATCHLIGHT_REQUIRE_ALL_FEATURES=ON" >&2
  exit 1
fi
# CMake wraps the message: read it as one line.
tr -s ' \n' ' ' <"$work/required.log" | grep -q "kiosk features would be left out: OpenCV core" \
  || { echo "FAILED: the refusal does not name OpenCV core:" >&2; tail -n 20 "$work/required.log" >&2; exit 1; }

configure optional -DHATCHLIGHT_REQUIRE_ALL_FEATURES=OFF \
  || { echo "FAILED: configure without the option stopped:" >&2; tail -n 20 "$work/optional.log" >&2; exit 1; }
grep -q "features on: .*models" "$work/optional.log" \
  && grep -q -- "- mixed reality: hatchlight mr-detect" "$work/optional.log" \
  || { echo "FAILED: the summary does not list what is on and what was left out" >&2; exit 1; }
echo "require_all_features: a missing backend stops the package configure and is named"
