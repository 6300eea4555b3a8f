#!/bin/bash
# The README's model pictures and figures (issue 14): each scene beside this file rendered by
# `hatchlight render` at 640x360 to docs/look/models/NAME.png, then each one's frame time against
# the default exhibit's in one run: ROUNDS alternating rounds (default 3) of every scene in turn,
# `render --width 1280 --height 720 --frames 30 --sweep light.azimuth=0:60` (the light moves
# every frame, so visibility and ink re-run, as the README's other cost tables), each scene's
# median of its rounds' medians printed as a Markdown table.
# The scenes read ../shared/data/meshes beside the checkout: the meshes are not in the
# repository, so this works only there.
# usage: docs/look/models/render.sh [HATCHLIGHT] [ROUNDS]
#   (from anywhere; HATCHLIGHT defaults to build/render/hatchlight of this checkout)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
hatchlight=${1:-$root/build/render/hatchlight}
rounds=${2:-3}
models=(spot teapot fandisk suzanne cube box01)
[[ -d $root/../shared/data/meshes ]] \
  || { echo "render.sh: $root/../shared/data/meshes is absent: these scenes need it" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export HATCHLIGHT_CACHE_DIR=$work/cache  # each model imported once, by the first render

for name in "${models[@]}"; do
  "$hatchlight" render --scene "$here/$name.toml" --width 640 --height 360 --out "$work/$name" \
    >"$work/$name.out" 2>"$work/$name.log" || { cat "$work/$name.log" >&2; exit 1; }
  mv "$work/$name/frame-0000.png" "$here/$name.png"
  prepared=$(grep -o "model [^ ]*: .*" "$work/$name.log" | head -1)
  echo "$name.png: $(cat "$work/$name.out"); $prepared"
done

# field KEY LINE: the value of KEY= in a summary line.
field() { tr ' ' '\n' <<<"$2" | sed -n "s/^$1=//p"; }
scenes=(default "${models[@]}")
for ((round = 1; round <= rounds; ++round)); do
  for name in "${scenes[@]}"; do
    scene=$here/$name.toml
    [[ $name == default ]] && scene=default
    line=$("$hatchlight" render --scene "$scene" --width 1280 --height 720 --frames 30 \
      --sweep light.azimuth=0:60 2>>"$work/timing.log")
    echo "$name $(field median_ms "$line") $(field p95_ms "$line") $(field peak_rss_mb "$line") \
$(field triangles "$line")" >>"$work/times"
  done
done
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg);" \
  "$(grep -c ^processor /proc/cpuinfo) cores"
echo
echo "| scene | median ms (rounds) | median | × default | p95 ms | peak RSS |" \
  "triangles drawn/loaded |"
echo "|---|---|---:|---:|---:|---:|---|"
awk '
  { order[$1] = order[$1] ? order[$1] : ++n; name[order[$1]] = $1
    ms[$1] = ms[$1] (ms[$1] == "" ? "" : ", ") $2; all[$1, ++count[$1]] = $2
    if ($3 > p95[$1]) p95[$1] = $3
    if ($4 > rss[$1]) rss[$1] = $4
    tri[$1] = $5 }
  function median(s,   k, i, j, t, v) {
    k = count[s]; for (i = 1; i <= k; ++i) v[i] = all[s, i]
    for (i = 2; i <= k; ++i)
      for (j = i; j > 1 && v[j - 1] > v[j]; --j) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
    return k % 2 ? v[(k + 1) / 2] : (v[k / 2] + v[k / 2 + 1]) / 2 }
  END {
    base = median("default")
    for (i = 1; i <= n; ++i) { s = name[i]; m = median(s)
      printf "| %s | %s | %.1f | %.2f | %.1f | %d MB | %s |\n",
        s, ms[s], m, m / base, p95[s], rss[s], tri[s] } }
' "$work/times"
