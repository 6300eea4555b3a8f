#!/bin/bash
# hatchlight prepare: every model of a scene imported, repaired and cached, then read from the
# cache; a bad model file is SCENE:LINE: object[i].model: PATH: message with a non-zero exit,
# from `prepare` and from `render`, NaN and all-degenerate models among them. The models
# are written here (the repository holds no model files). No frame is drawn: every `render` here is
# refused.
# usage: prepare_models.sh HATCHLIGHT
set -euo pipefail
hatchlight=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "prepare_models: FAILED: $*" >&2; exit 1; }

# A tetrahedron, each corner written once per facet as STL does.
facet() { printf 'facet normal 0 0 0\nouter loop\nvertex %s\nvertex %s\nvertex %s\nendloop\nendfacet\n' "$@"; }
{
  echo "solid tetra"
  facet "0 0 0" "0 1 0" "1 0 0"
  facet "0 0 0" "1 0 0" "0 0 1"
  facet "0 0 0" "0 0 1" "0 1 0"
  facet "1 0 0" "0 1 0" "0 0 1"
  echo "endsolid tetra"
} >"$work/tetra.stl"
cat >"$work/scene.toml" <<'TOML'
[camera]
eye_m = [0, 1, 4]

[[object]]
name = "tetra"
model = "tetra.stl"
fit_size_m = 1.0
TOML

first=$("$hatchlight" prepare --scene "$work/scene.toml" --cache-dir "$work/cache")
echo "$first"
grep -q 'object\[0\] tetra: .*tetra.stl: .*closed; 4 triangles; prepared and cached' \
  <<<"$first" || fail "first prepare: $first"
ls "$work"/cache/models/*.mesh >/dev/null || fail "no cache file in $work/cache/models"
second=$("$hatchlight" prepare --scene "$work/scene.toml" --cache-dir "$work/cache")
grep -q 'already cached, read' <<<"$second" || fail "second prepare did not read the cache: $second"

# A corrupt cache file is ignored and rebuilt.
printf 'HLMODEL\ngarbage' >"$(ls "$work"/cache/models/*.mesh)"
third=$("$hatchlight" prepare --scene "$work/scene.toml" --cache-dir "$work/cache" 2>"$work/log")
grep -q 'prepared and cached' <<<"$third" || fail "corrupt cache not rebuilt: $third"
grep -q 'ignoring model cache file' "$work/log" || fail "no warning for the corrupt cache"

# Bad model files: the scene's file, line and field, and the model's path.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n' >"$work/bad.obj"
sed 's/tetra.stl/bad.obj/' "$work/scene.toml" >"$work/bad.toml"
for command in "prepare --scene $work/bad.toml --cache-dir $work/cache" \
               "render --scene $work/bad.toml --frames 1 --width 32 --height 18 --out $work/out"; do
  if "$hatchlight" $command 2>"$work/err"; then fail "$command succeeded on a bad model"; fi
  grep -q "$work/bad.toml:6: object\[0\].model: bad.obj: " "$work/err" || fail "$command: $(cat "$work/err")"
done
# Hostile numbers and nothing to draw, through the real child process (`render` imports in
# `hatchlight import-model`; the unit tests import in-process): its words reach the scene's error.
printf 'v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$work/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 3 2 1\nf 1 1 2\n' >"$work/flat.obj"  # all degenerate
# (Huge positions take the same check as NaN: model_scene_test.cpp.)
for case in "nan.obj:a position that is not a finite number" \
            "flat.obj:nothing to draw: all 3 triangles are degenerate"; do
  model=${case%%:*} words=${case#*:}
  sed "s/tetra.stl/$model/" "$work/scene.toml" >"$work/hostile.toml"
  if "$hatchlight" render --scene "$work/hostile.toml" --frames 1 --width 32 --height 18 \
       --out "$work/out" 2>"$work/err"; then
    fail "render succeeded on $model"
  fi
  grep -q "$work/hostile.toml:6: object\[0\].model: $model: .*$words" "$work/err" \
    || fail "$model: $(cat "$work/err")"
done
echo "prepare_models: passed"
