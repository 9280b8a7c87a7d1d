#!/usr/bin/env bash
# What stripping to a variant collection saves, in one run:
#   tutorial   examples/tutorial's shader, full build vs the collection of every example scene
#   large lit  bench/stripping/make_large_lit.py's shader (multi_compile_fwdbase, fog, three
#              shader_features: 1,576 variants) vs the collection of bench/stripping/*.scene.json
# Each build is cold (--no-cache), -j JOBS; full and stripped builds alternate, REPEATS times,
# and the table shows medians. Every stripped build is then rendered strictly (a missing
# variant fails the run).
#
# usage: bench/stripping/run.sh [--work DIR] [--jobs N] [--repeats N]
# Environment: PRISM (default: the repository's build/bin/prism), copied into WORK first.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
PRISM="${PRISM:-$repo/build/bin/prism}"
work=/tmp/prism-stripping-bench
jobs=2
repeats=3
while [[ $# -gt 0 ]]; do
  case "$1" in
    --work) work="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --repeats) repeats="$2"; shift 2 ;;
    *) echo "usage: $0 [--work DIR] [--jobs N] [--repeats N]" >&2; exit 2 ;;
  esac
done

rm -rf "$work" && mkdir -p "$work/large" "$work/raw"
cp "$PRISM" "$work/prism" && PRISM="$work/prism"
export PRISM_SHADERLIB="$repo/shaderlib"

python3 "$here/make_large_lit.py" "$work/large"
cp "$here"/*.scene.json "$work/large/"
"$PRISM" collect "$repo"/examples/scenes/*.scene.json -o "$work/tutorial.collection.json" >/dev/null
"$PRISM" collect "$work"/large/*.scene.json -o "$work/large.collection.json" >/dev/null

# build NAME SHADER MODE RUN: one cold build; its --json stats go to raw/NAME-MODE-RUN.json
build() {
  local name=$1 shader=$2 mode=$3 run=$4 extra=()
  [[ $mode == stripped ]] && extra=(--collection "$work/$name.collection.json")
  local out="$work/out/$name-$mode-$run"
  rm -rf "$out"
  "$PRISM" compile "$shader" -o "$out" --no-cache -j "$jobs" --max-variants 100000 --json "${extra[@]}" \
    > "$work/raw/$name-$mode-$run.json" 2>/dev/null
}

shaders=("tutorial:$repo/examples/tutorial/My First Lighting Shader.shader" "large:$work/large/LargeLit.shader")
for ((run = 1; run <= repeats; ++run)); do
  for entry in "${shaders[@]}"; do
    name=${entry%%:*} shader=${entry#*:}
    build "$name" "$shader" full "$run"
    build "$name" "$shader" stripped "$run"
  done
done

# Per example scene: the tutorial stripped to that scene alone.
for scene in "$repo"/examples/scenes/*.scene.json; do
  base=$(basename "$scene" .scene.json)
  "$PRISM" collect "$scene" -o "$work/scene-$base.collection.json" >/dev/null
  for ((run = 1; run <= repeats; ++run)); do
    rm -rf "$work/out/scene-$base"
    "$PRISM" compile "$repo/examples/tutorial/My First Lighting Shader.shader" -o "$work/out/scene-$base" --no-cache \
      -j "$jobs" --json --collection "$work/scene-$base.collection.json" > "$work/raw/scene-$base-stripped-$run.json" 2>/dev/null
  done
done

# The stripped manifests draw every scene strictly (the gamma ones: the builds are gamma).
for scene in "$repo"/examples/scenes/*.scene.json; do
  grep -q '"colorSpace": *"linear"' "$scene" && continue
  "$PRISM" render "$scene" --manifest "$work/out/tutorial-stripped-1" -o "$work/check.png" >/dev/null
done
for scene in "$work"/large/*.scene.json; do
  "$PRISM" render "$scene" --manifest "$work/out/large-stripped-1" -o "$work/check.png" >/dev/null
done

median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
stat() { for ((run = 1; run <= repeats; ++run)); do jq -r ".shaders[0].$3" "$work/raw/$1-$2-$run.json"; done | median; }

{
  echo "| shader | build | variants | stripped | unique stage programs | blobs | bytes | wall (s, median of $repeats) |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|"
  for entry in "${shaders[@]}"; do
    name=${entry%%:*}
    for mode in full stripped; do
      echo "| $name | $mode | $(stat $name $mode variants) | $(stat $name $mode strippedVariants) |" \
           "$(stat $name $mode uniqueStagePrograms) | $(stat $name $mode blobs) | $(stat $name $mode bytes) |" \
           "$(stat $name $mode seconds) |"
    done
  done
  echo
  echo "| shader | variants kept | compile time stripped / full | bytes stripped / full |"
  echo "|---|---:|---:|---:|"
  for entry in "${shaders[@]}"; do
    name=${entry%%:*}
    awk -v n="$name" -v vf="$(stat $name full variants)" -v vs="$(stat $name stripped variants)" \
        -v tf="$(stat $name full seconds)" -v ts="$(stat $name stripped seconds)" \
        -v bf="$(stat $name full bytes)" -v bs="$(stat $name stripped bytes)" \
        'BEGIN {printf "| %s | %d of %d (%.1f%%) | %.3f | %.3f |\n", n, vs, vf, 100 * vs / vf, ts / tf, bs / bf}'
  done
  echo
  echo "Per example scene: the tutorial shader stripped to what that scene draws (full build: $(stat tutorial full variants) variants, $(stat tutorial full bytes) bytes, $(stat tutorial full seconds) s)."
  echo
  echo "| scene | variants kept | bytes | compile time stripped / full |"
  echo "|---|---:|---:|---:|"
  for scene in "$repo"/examples/scenes/*.scene.json; do
    base=$(basename "$scene" .scene.json)
    awk -v n="$base" -v vs="$(stat scene-$base stripped variants)" -v vf="$(stat tutorial full variants)" \
        -v bs="$(stat scene-$base stripped bytes)" -v ts="$(stat scene-$base stripped seconds)" \
        -v tf="$(stat tutorial full seconds)" 'BEGIN {printf "| %s | %d of %d | %d | %.2f |\n", n, vs, vf, bs, ts / tf}'
  done
} | tee "$work/results.md"
