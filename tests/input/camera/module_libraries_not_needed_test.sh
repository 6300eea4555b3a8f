#!/bin/bash
# The programs load what would weigh on them as modules and must not link it themselves: the
# libcamera frame source (hatchlight-camera-libcamera.so; linked, the core packages would be
# pinned to one libcamera ABI), OpenCV's videoio (hatchlight-camera-file.so) and imgcodecs
# (hatchlight-image-codecs.so), which with their codecs (ffmpeg, GStreamer, GDAL, poppler) are
# some 40 MB resident in every process that maps them at start.
# usage: module_libraries_not_needed_test.sh PROGRAM...
set -euo pipefail
(( $# > 0 )) || { echo "usage: $0 PROGRAM..." >&2; exit 2; }
# library (a grep -E pattern of NEEDED names) and the module that alone may link it
modules=(
  "libcamera:hatchlight-camera-libcamera.so"
  "libopencv_videoio:hatchlight-camera-file.so"
  "libopencv_imgcodecs:hatchlight-image-codecs.so"
)
status=0
for program in "$@"; do
  needed=$(readelf -d "$program" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
  [[ -n $needed ]] || { echo "FAILED: readelf lists no NEEDED library in $program" >&2; exit 1; }
  for entry in "${modules[@]}"; do
    library=${entry%%:*} module=${entry#*:}
    if grep -i "^$library" <<<"$needed"; then
      echo "FAILED: ${program##*/} links $library (above); only $module may" >&2
      status=1
    else
      echo "ok: ${program##*/} links no $library ($(wc -l <<<"$needed") NEEDED libraries)"
    fi
  done
done
exit $status
